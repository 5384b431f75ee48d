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

rng: 3649129622793372167 17684728785047493432 10556317862592509963 277390491932887823 14131136875302782002 7657094165171470027 8189021198637765943 10672887157579989072 14041191208808587318 10462565227023410698 2244908490245612867 13791316922025013250 12523403949273567996 11998808626003132424 12012029693334633210 13027072171126884484 14060902213104005338 11140690163144056571 13981764110359240768 8439985133908966397 14193637632090665708 12916285125492375743 14751700535381956011 12019113564724130159 15978006920083059996 4598353572135322090 15834540290938529950 2045948779754028836 16055281781779618829 479734241705939114 11439572255122015842 8972897293849814340 4321891652191014886 15682852767120750195 17391900784602645198 16913355029787974615 9895039428095798742 4861713896412659086 5680466518686291267 8129848088554436609 8515426023085002293 3416100081619819744 1019625048743269057 3010372395033095568 15084943166058602263 14161685021432730271 2477726773915229902 608091434625468748 15020049069325665746 194455495820397429 1779280133333415727 15215496514410602597 2784079518073279367 9584165076890006592 12332546577308016399 17655859637892450825 17476210826249578604 10908278242192352714 9914434727872579271 4988371790854604052 5569022969278255659 6349920431347714939 749874419216720389 5276953821295422994 5351559732913597540 11045741184048594684 2841999900742916065 15827262528210855609 1686129973630149669 10172214338980033121 15050096781091968072 5616521512057033221 16448587787488426209 13238918859394922069 12990329304753849883 17068710725308350143 14578357084540215720 16590026513710728840 454286563008825167 8222312970194869263 15191236444422486652 732611457522745011 1579476287757079338 3103878192924404640 8847220167378305496 2159023605024743673 1659177462210130821 7561071433000659876 12491155031058343770 2798556439557595491 6544377906649772541 17665724428865618105 880568467010829219 822982259056425032 13813659769699820234 13188073999991266779 5224262683275714459 17898934639038266829 5693809928507223079 7493228981021789912 4533898994183426103 5572127855239960817 9728461588595025483 3801866460358528546 13355853442967412639 15633318990008203280 11677081585506273096 17557316731692134834 19984967421343335 7334394557913395256 16333341693386482043 9320529012102267352 9251853919987419080 8383361964413053165 4851315650407980726 17814819428687083475 13730356133918938031 595747907844390305 7092087840390096594 2816004682179762481 5041985700178532095 15827328564592527053 8125457290893072539 6979581764278590836 3172307537551731344 10763896886895562103 11337106193961259470 4427369327854856505 17210347898134948337 10630897209902330234 4086929431458081978 12205027742324887517 10315373049128848829 7815960195426291519 6149888618107792079 458859119365477017 13675218184493732711 2387447767897109101 5863956610234962063 12472035844622369907 7229749623751445280 9905121769259234240 13965450206323781894 14599011008189454802 13974252135544779498 15576841589088369237 6154628626188681210 3308691252619768088 8943262828613736596 8625811973236211513 11089340624464546676 13184112009824414495 869776478587389316 13854994154003053656 18175993493759085870 9542067636697495806 5515410553407548363 12279752310967743616 3371777125991029401 14444710227061833194 8579411481253691578 1719016130963631396 14355293341217377541 4002695310253837350 4843057290452409533 4573873004900124266 12818070723154706648 2066505970677883689 4862886764795383454 17421827698256602077 7310306094962118114 439476345239070321 17363211101340624338 14219337522971638139 7930590894098246241 4195959591417300171 1153336445367696838 6836258327503804123 9838213848089880371 8426871017219425280 15649917770243789092 17330281647532674492 12505228880579396676 6055325784053718755 4519994580255594796 5306915505906805860 17133526900441152167 11700954790388702318 7434444434721780076 11313676500720432883 17608498152525681697 2750975451807413867 16825282341634423502 8577440983729924095 10210641398700573643 18123256305481845209 2121043856913319360 4522431896883350355 15082784892512782751 10957634291883470039 1368743863332351629 10527523432045702642 7377799305059176270 17437207533434970208 11270712119269603321 12578117725868242618 5044468597704300454 12830998960111288284 7302360041896887057 15926298652360821934 4660472767987888043 5402037760892460428 6928196430428620911 2144379787083472018 10827346840066689225 14297522723602605204 15608041120369287504 1367983503735717721 14657274355255849478 12994550610399317695 3842964831217443970 1908455880164801609 2626711183532781068 18225046417712616968 15767435443267272809 14017754907854294526 12195951917301089363 13545430966767658597 3893377605873532746 9849460193283758434 8886525291873352348 2992187305416758340 4410891755174117160 16307224367483610745 9476021890914159769 14316266912505679131 13413399221771662734 6605432485296881833 14708204121675004476 5032266802548316797 6381757830443528073 11691405936351528876 8470878024004557610 13196351294052256716 16498878022806214628 14276932132950540820 13230129083580812546 2292002692264750164 7500981428020369969 3213102134646976561 4723218424574983318 870262117632588644 9112139862533552875 7361066116424741769 202293546048709405 15242994503307986214 14908801154226590700 16223909262352989997 11646782561676529881 14011473269117630786 13172409466343949495 3344461089982333058 11055098508977501775 533849753839524772 7827792949604336993 3285760465798343877 5252525847149371224 1128056135755363437 4972421401851721364 4850507509397466427 13683614458069808766 9769747201016281970 14217854772271913226 15973740401286529508 16528536380798067808 276161765113280472 14428885466810728247 2703808356124947807 17150897897135034784 15055730470582025911 15639141800868991 7229548054270490179 8614122732899182887 16723285510320086679 3244644942796244191 8704273671047175297 10189434103869262283 14955710354325506842 6000393050265380616 17547943425616195530 10715688162869987015 10196083618085447231 3215960542400414196 4791427342110695816 11126014715514632064 10679303348923803994 18401941602237053976 14222691023117273855 6447196744026285704 13360230725582625095 15384570627692997529 10624362409758400481 14034150133271552729 13908710645288935088 6497991727775618222 15496961055116878442 7569195472550419503 15994578828855555892 11303357868442175076 3703145341206315608 1961673938921231156 1575952415982010388 196
next_genome_id: 10100
next_species_id: 129
threshold: 6
innovations:
  next_node: 12
  next_innovation: 26
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 9, 20], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 10, 22], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 11, 24], [9, 8, 21], [10, 6, 23], [11, 7, 25]]
  splits: [[0, 8, 9], [1, 6, 10], [4, 7, 11]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5185441085229217, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.23710013040723754, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5683935484982547, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4469676633401364, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.30628475181541626, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8468356459473289, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4447667995681206, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.27474908336904713, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4845860429087093, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7688562754823347, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2804613603495634, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.1796494812448335, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.42282354619594725, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2088161593471332, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1460302823152495, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5135441073422049, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.25768254885318886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0940174976731214, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.31781298652019796, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3013010394226212, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3228834651617034, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.23710013040723754, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5683935484982547, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2554898468865193, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.11334276253528866, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.054335128381770126, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.27895438200672923, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.27474908336904713, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6943462713869355, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.967213687455136, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9880146901284613, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.1796494812448335, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.40084448586931554, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7529332932232533, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0901026758601136, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8748742450754772, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.08823471781015435, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7633877114872776, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.39791597442594995, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.647230821645157, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9882566935571363, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.12023151857043407, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5683935484982547, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2554898468865193, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.11334276253528866, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3973732671733248, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1572560726006119, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.19208374293653568, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8566895768541358, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.967213687455136, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9880146901284613, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4035235375112245, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1683597914439785, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.437991424880426, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0901026758601136, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6423742856382524, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.08823471781015435, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7633877114872776, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.39791597442594995, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.647230821645157, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5185441085229217, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.10038127316129092, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.41565511461625015, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.541342880706846, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.880931919889657, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.4453880191381323, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.924834946954004, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2288970708242754, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.594051458109627, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7688562754823347, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2278190825018247, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.08290799005713596, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3992729659219461, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6767848535377987, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7321538839504655, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.053727120707351, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.25768254885318886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6474054106417597, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.008564447248548879, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3319392925966318, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23215633781314216, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.23710013040723754, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5683935484982547, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.585596823118816, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.13702906830807976, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5524413472940555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.31401738743959157, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.11861389069361566, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4845860429087093, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.967213687455136, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2804613603495634, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.37856583857849335, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1838876453375635, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6767848535377987, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0901026758601136, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9763515518177999, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.08823471781015435, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6370397691988334, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.31781298652019796, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.9716902134625, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9882566935571363, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.23710013040723754, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8066416138289363, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4226259794938704, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.30628475181541626, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8695824324246642, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.27895438200672923, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2288970708242754, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9403930558430077, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.967213687455136, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4767977445559618, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.1796494812448335, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.33601753407519236, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5617933724490418, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0901026758601136, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6423742856382524, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6535972625146501, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6474054106417597, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.39791597442594995, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1044826326594892, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.19314794740989, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4059322397652215, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1477187761670251, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.014455355388283, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.27238576452914776, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.446862228609419, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.924834946954004, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.43528383645619395, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8566895768541358, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6171607728706565, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3824930749064692, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9812021413146399, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.40084448586931554, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6767848535377987, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0901026758601136, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6423742856382524, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2883580155894634, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.198724341218183, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.39791597442594995, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.864627653882387, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5185441085229217, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.35350571247991897, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5683935484982547, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4469676633401364, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.10344221862945546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8468356459473289, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4447667995681206, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.27474908336904713, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6972805311843254, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8880322362352954, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3883810105845042, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.1796494812448335, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.42282354619594725, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2088161593471332, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8117647085527844, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5135441073422049, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.25768254885318886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.731806779845961, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.31781298652019796, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7744885335560956, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5185441085229217, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.43599016444235106, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5683935484982547, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2554898468865193, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.11334276253528866, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3973732671733248, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4044369054007268, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.27474908336904713, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9403930558430077, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.967213687455136, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2278190825018247, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7421227953351202, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.21403004166519987, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6767848535377987, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7321538839504655, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6232267972745273, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.25768254885318886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9401697639227247, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.39791597442594995, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.864627653882387, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9882566935571363, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.23710013040723754, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9896166198876923, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2554898468865193, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.11334276253528866, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3973732671733248, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.27895438200672923, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8825699724869689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.532904238986672, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.967213687455136, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9880146901284613, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.1796494812448335, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.40084448586931554, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6767848535377987, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0901026758601136, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6423742856382524, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.08823471781015435, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7633877114872776, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.39791597442594995, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.647230821645157, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5185441085229217, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2165019380020299, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5683935484982547, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.541342880706846, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.30628475181541626, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.446862228609419, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.47887138967070436, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2288970708242754, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7207384734598379, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5156035723013983, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2804613603495634, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.1796494812448335, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1481207862613878, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9424921628367193, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7321538839504655, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4510079890599883, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.25768254885318886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6474054106417597, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.008564447248548879, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5417100820185832, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5185441085229217, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2187496202679154, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10806188500658442, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4469676633401364, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.28312519206758, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8468356459473289, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.924834946954004, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.27474908336904713, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9403930558430077, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7688562754823347, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7303560639505955, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.1796494812448335, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.42282354619594725, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6767848535377987, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7321538839504655, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6232267972745273, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.25768254885318886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6474054106417597, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.01745910174158473, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.864627653882387, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4499506622734867, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4957284145193098, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5683935484982547, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7013187087409329, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1948679218523988, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8468356459473289, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4447667995681206, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.11861389069361566, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4845860429087093, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8880322362352954, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2804613603495634, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.03396215853078996, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2424741672976175, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7797474010021237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9435316270121863, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6423742856382524, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9691450738770262, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6474054106417597, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.31781298652019796, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2383430495838086, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5185441085229217, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2326592903746296, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5683935484982547, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4453494410070822, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.30628475181541626, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21008243706022672, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.924834946954004, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2288970708242754, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9403930558430077, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0182591629862483, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2804613603495634, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6105277622417002, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5773420119627792, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4692141176116948, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7321538839504655, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1180357265752086, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.25768254885318886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0734493658222166, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6236901682650386, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.864627653882387, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5185441085229217, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.23710013040723754, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5683935484982547, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6368159787926188, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20171254300949903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8468356459473289, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0684070647357046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.27474908336904713, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4845860429087093, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8471247478919233, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2804613603495634, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.1796494812448335, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.40084448586931554, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2088161593471332, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0901026758601136, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6423742856382524, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5352946443467808, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0940174976731214, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.09039191615268838, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.647230821645157, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5185441085229217, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3878714451387644, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5683935484982547, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4453494410070822, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0340275977778504, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.34577431132945324, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4447667995681206, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.27474908336904713, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4845860429087093, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5156035723013983, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8759843944334023, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.1796494812448335, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.42282354619594725, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4692141176116948, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8989951733551216, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5135441073422049, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.25768254885318886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0940174976731214, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.31781298652019796, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3013010394226212, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5185441085229217, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.23710013040723754, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5683935484982547, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4469676633401364, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.17338159353463392, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9812386920164612, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3212870499854382, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.27474908336904713, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2449216573977602, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7688562754823347, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2071361690206026, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.1796494812448335, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2583167893224998, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2088161593471332, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1460302823152495, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4003680656430958, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.25768254885318886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0940174976731214, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.578723774496309, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3013010394226212, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6261775191682428, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.23710013040723754, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5683935484982547, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2554898468865193, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.11334276253528866, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3973732671733248, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.924834946954004, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2288970708242754, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8566895768541358, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7679099227977484, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9880146901284613, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.07324443363122582, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.40084448586931554, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6767848535377987, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7321538839504655, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6232267972745273, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.08823471781015435, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7633877114872776, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.39791597442594995, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.864627653882387, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.03317279009937191, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2326592903746296, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.944463587206603, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4374330720866051, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.30628475181541626, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.15763726717937498, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.548968615270713, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.608064249398177, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5107369062570328, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2797768428072525, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2804613603495634, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.1796494812448335, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4020969671356176, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4692141176116948, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5096547327174052, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5135441073422049, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.25768254885318886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0734493658222166, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6148545012492703, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5417100820185832, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4499506622734867, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3076002545137097, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1993755147589521, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.541342880706846, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.0010119622559438546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8468356459473289, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.924834946954004, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2288970708242754, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9403930558430077, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7688562754823347, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0492837197933893, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5037982283686245, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2424741672976175, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6767848535377987, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.094615116413369, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6423742856382524, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8048780099571519, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6474054106417597, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6756600163760693, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7744885335560956, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5185441085229217, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.23710013040723754, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8595371693793958, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4469676633401364, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3841699968738238, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3973732671733248, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.27895438200672923, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15248775356200694, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4845860429087093, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.967213687455136, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2804613603495634, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.1796494812448335, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5756025339659441, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2088161593471332, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2284255210668378, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5135441073422049, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.08823471781015435, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7633877114872776, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.39791597442594995, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3013010394226212, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5185441085229217, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.10038127316129092, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5683935484982547, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.541342880706846, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.06808567562861778, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.446862228609419, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.924834946954004, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4602246475823935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9403930558430077, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2181418800809087, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2278190825018247, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.1796494812448335, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5766087550747045, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.810428977087481, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3117272679205627, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.05796536598166491, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.25768254885318886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6474054106417597, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.008564447248548879, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.864627653882387, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5185441085229217, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.23710013040723754, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5683935484982547, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4469676633401364, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.30628475181541626, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8468356459473289, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16776724518117947, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.27474908336904713, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4845860429087093, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9599385464488372, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3962797096964192, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.1796494812448335, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.42282354619594725, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7094378594553694, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6774075089130608, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5135441073422049, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.25768254885318886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.927880595024011, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.31781298652019796, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3013010394226212, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5344841927650146, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.386159250360847, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5683935484982547, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4469676633401364, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.30628475181541626, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8468356459473289, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4447667995681206, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.09622277048587874, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4845860429087093, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7688562754823347, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5974208801697172, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.1796494812448335, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.42282354619594725, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2088161593471332, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.577444682449589, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5135441073422049, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.25768254885318886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0940174976731214, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9113254153747007, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3013010394226212, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4499506622734867, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.33809314944656754, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.79021330724877, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0788079473855419, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.10344221862945546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8468356459473289, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4447667995681206, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.11861389069361566, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4845860429087093, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8880322362352954, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2788216985052376, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.27654451221977605, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2424741672976175, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6767848535377987, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2835222364980985, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3837179511067936, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9691450738770262, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6474054106417597, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6616559657508516, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7744885335560956, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5185441085229217, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17667063065040844, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5683935484982547, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.39176650455890294, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.30628475181541626, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8468356459473289, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.924834946954004, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.27474908336904713, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6217713833805814, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0106780911747193, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2278190825018247, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.1796494812448335, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.40084448586931554, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6767848535377987, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7321538839504655, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5135441073422049, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.25768254885318886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6474054106417597, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.31781298652019796, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3013010394226212, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5185441085229217, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17227120880199082, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5683935484982547, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2554898468865193, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.15643016759986633, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9777707081296507, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.27895438200672923, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.27474908336904713, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8566895768541358, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.967213687455136, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2804613603495634, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6632381528821756, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.42282354619594725, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6767848535377987, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.84196752406842, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6423742856382524, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9000494202280862, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.526610899607442, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.39791597442594995, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3013010394226212, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4218581465827022, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2326592903746296, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5683935484982547, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4453494410070822, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.30628475181541626, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.15763726717937498, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9281652962047051, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10552262669705473, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.471745348594296, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6739321520256838, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2804613603495634, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.1796494812448335, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.21878104064546028, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4692141176116948, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8989951733551216, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5135441073422049, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6800877022099745, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0734493658222166, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2806143735792861, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5417100820185832, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5185441085229217, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.10038127316129092, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5683935484982547, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.541342880706846, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.30628475181541626, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.446862228609419, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.924834946954004, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2288970708242754, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2443629757899246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7688562754823347, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2278190825018247, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.1796494812448335, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.40084448586931554, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6767848535377987, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7321538839504655, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6232267972745273, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.22941405961468386, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6474054106417597, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.008564447248548879, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.864627653882387, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5185441085229217, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.23710013040723754, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3906112081195966, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2554898468865193, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8222377446578388, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8468356459473289, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4447667995681206, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.27474908336904713, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4845860429087093, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.967213687455136, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9880146901284613, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6608578428518745, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.40084448586931554, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2088161593471332, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0901026758601136, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6423742856382524, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.25768254885318886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7633877114872776, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7778594561318977, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.647230821645157, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.03317279009937191, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2326592903746296, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5683935484982547, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4453494410070822, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.30628475181541626, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.15763726717937498, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09536110095048268, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.09019776223172513, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4845860429087093, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7757384892370245, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2804613603495634, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.1796494812448335, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4020969671356176, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6767848535377987, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2835222364980985, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5135441073422049, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9691450738770262, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5924626504948165, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2425395438709328, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5417100820185832, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5185441085229217, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.04933926296886204, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5683935484982547, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7041157534168067, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.30628475181541626, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.24610012789524088, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4447667995681206, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5182236591838383, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.0024610963340880865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8190655668971366, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2804613603495634, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.1796494812448335, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6226291521686179, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2088161593471332, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1460302823152495, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5135441073422049, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.25768254885318886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0940174976731214, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6236901682650386, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3013010394226212, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9882566935571363, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.23710013040723754, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5683935484982547, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2554898468865193, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.008854406408955004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.49172610894767826, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.27895438200672923, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.27474908336904713, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8566895768541358, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.967213687455136, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9880146901284613, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1373654538008648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.30386477828786196, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6767848535377987, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0901026758601136, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6423742856382524, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5914762853348706, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7633877114872776, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.39791597442594995, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.647230821645157, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5185441085229217, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.10038127316129092, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6441778164509534, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4469676633401364, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.30628475181541626, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.446862228609419, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4447667995681206, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.27474908336904713, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6869481421974327, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7688562754823347, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.719800433618583, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.1796494812448335, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.42282354619594725, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2088161593471332, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1460302823152495, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6232267972745273, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.25768254885318886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.834849153568596, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.008564447248548879, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.864627653882387, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9882566935571363, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7424272650542563, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.015057442322679693, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2554898468865193, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.30628475181541626, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.194712656147205, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08730750201349302, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.33976889133666544, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.25825154204406076, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.967213687455136, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2804613603495634, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6462316978210134, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5224358427571408, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.014700235702258, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1460302823152495, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6423742856382524, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.08823471781015435, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.096923082367943, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.39791597442594995, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.647230821645157, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5185441085229217, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.23710013040723754, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5683935484982547, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8550127572654119, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7571729950913746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6854148093548826, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.776342902251916, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.11167481442855093, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4845860429087093, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.291013211889304, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7469403465339703, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.1796494812448335, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.42282354619594725, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2088161593471332, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1460302823152495, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.986164448012837, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.25768254885318886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.149372390058391, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.31781298652019796, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3013010394226212, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.03317279009937191, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2326592903746296, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.34525121994268454, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2554898468865193, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.11334276253528866, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10180515433129322, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2601595733109958, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1619569137940814, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8566895768541358, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5156035723013983, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9880146901284613, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.18786378672816323, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.993496541784411, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6767848535377987, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8989951733551216, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5135441073422049, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.08823471781015435, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0734493658222166, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.35381387038319323, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.248333558916198, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8222270034721884, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5876897028699278, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5683935484982547, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2554898468865193, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.11334276253528866, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.15763726717937498, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.27895438200672923, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1619569137940814, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8566895768541358, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.967213687455136, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2804613603495634, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.34112913463061356, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4020969671356176, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6767848535377987, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8989951733551216, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.47715679843293635, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.08823471781015435, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7912547204423177, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.39791597442594995, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4626066153215951, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.96117795083942, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6728911197448576, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.256712274911715, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6895089754482526, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8709910664730005, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2921243440936953, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3300985164907615, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44040756803823583, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23202467405388494, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.87282399284192, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.10397407102534784, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1682372224877815, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8085216130226621, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.7950352307562025, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0024018205221013, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.997908582941732, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5980143965116371, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.25306083042215155, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6126040652814666, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.110007602187942, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.96117795083942, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6728911197448576, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.368207162887585, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7524666627064294, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.90107079225682, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.200308319509946, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3611397063319426, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.22625224120179216, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4512747843334054, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.1128025975138485, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.43352847490347174, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3949594008993547, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.24223931066619742, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.7950352307562025, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0024018205221013, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.997908582941732, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5980143965116371, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6747991175022672, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2160451548115319, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5102223691647054, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.576370575438646, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6728911197448576, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.665043339834951, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1622242966595404, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1768106323620118, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.011640462989850775, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7337401167279451, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5155497229271737, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23469610339354552, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.87282399284192, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.0796609143411034, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.32160037181403156, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8085216130226621, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.7950352307562025, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6862117392059532, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.785084433279964, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5980143965116371, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.25306083042215155, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4268272050517226, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.30678656768631923, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.21058874003268047, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6728911197448576, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.256712274911715, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6895089754482526, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.90107079225682, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.04354349068765587, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7337401167279451, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44040756803823583, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.012292502003503, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.1128025975138485, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.43352847490347174, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3949594008993547, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9684696302933364, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.3070307492182147, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.139572404242786, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.997908582941732, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5980143965116371, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.37516462373315806, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1893798557221587, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5792388584428059, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.96117795083942, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6728911197448576, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.665043339834951, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3222773447086935, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1768106323620118, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.011640462989850775, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7337401167279451, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4052718615877057, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3283853984296483, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.87282399284192, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8019242223146732, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.32160037181403156, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8085216130226621, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.7950352307562025, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6862117392059532, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.6089057803709323, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5980143965116371, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.25306083042215155, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4268272050517226, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.30678656768631923, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.96117795083942, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6728911197448576, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.665043339834951, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3222773447086935, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8709910664730005, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.011640462989850775, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.966073862490367, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44040756803823583, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5995464667143324, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.87282399284192, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4260334692167839, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6203704732889614, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8085216130226621, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.9290892736207943, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0024018205221013, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.423138161186453, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1973264167330044, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.25306083042215155, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2519827876840446, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9411616491727892, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2562185396570742, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6728911197448576, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.256712274911715, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6895089754482526, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8709910664730005, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2921243440936953, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3300985164907615, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44040756803823583, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23202467405388494, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.87282399284192, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.10397407102534784, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.07057125278130524, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8085216130226621, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.7950352307562025, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5156490592753862, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.997908582941732, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5980143965116371, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.796273633539575, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6126040652814666, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.110007602187942, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.96117795083942, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6728911197448576, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.337006693056418, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9124905785295334, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8709910664730005, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2921243440936953, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7337401167279451, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44040756803823583, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5995464667143324, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.1128025975138485, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.43352847490347174, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3949594008993547, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6392222872732573, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.7950352307562025, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0024018205221013, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.997908582941732, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5980143965116371, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.25306083042215155, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6126040652814666, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.110007602187942, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.96117795083942, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6728911197448576, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.665043339834951, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3222773447086935, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1768106323620118, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.011640462989850775, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7337401167279451, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4052718615877057, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5181664625049027, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7776011177463844, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.10397407102534784, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.32160037181403156, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8085216130226621, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.7950352307562025, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0024018205221013, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.785084433279964, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5980143965116371, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.25306083042215155, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6126040652814666, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.30678656768631923, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.96117795083942, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6728911197448576, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.256712274911715, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7808222556906675, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8709910664730005, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2921243440936953, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3300985164907615, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6867912902058797, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23202467405388494, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.9330330554968174, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.04408504985197309, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6879374379267872, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8085216130226621, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.646080817587884, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0024018205221013, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.997908582941732, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5980143965116371, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.25306083042215155, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6126040652814666, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.110007602187942, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.782582298305824, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6728911197448576, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.998886202532936, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3222773447086935, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1768106323620118, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.011640462989850775, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7337401167279451, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4052718615877057, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5995464667143324, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.87282399284192, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2652711272895336, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.32160037181403156, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8721803000074589, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.7950352307562025, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6275149138522129, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.430204576067719, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5980143965116371, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.25306083042215155, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4268272050517226, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.018618027581948415, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.96117795083942, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4114573565168357, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.368207162887585, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7524666627064294, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.378210514441844, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2921243440936953, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17634215883218474, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44040756803823583, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5995464667143324, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.87282399284192, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8952184160743399, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3949594008993547, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8085216130226621, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.7950352307562025, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0024018205221013, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.997908582941732, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5980143965116371, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.25306083042215155, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2768332982364099, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.110007602187942, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5596002882472095, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6728911197448576, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.6677545529657904, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3222773447086935, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.964501729019931, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.011640462989850775, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7337401167279451, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4052718615877057, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5995464667143324, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.055453505266819, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.16619719138282962, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.32160037181403156, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8085216130226621, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.7950352307562025, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6199545773513283, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.785084433279964, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5980143965116371, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.25306083042215155, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4268272050517226, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.018418074971186582, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.6622453131161925, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4096776005654477, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5426927258980483, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8927468693673664, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8931671535785051, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.347027783368709, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3878924445142653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2719543907681325, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2229585228739746, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3281554759557963, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5618980018821074, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.21878977182978665, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.1614607126751024, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.3097861896106804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.580893968106865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.45214752567982136, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1246427768666761, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4394689990420806, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4777536134352067, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.0723305261941984, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.6622453131161925, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3206702820277314, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4579730530404413, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.35221266481617963, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8931671535785051, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.347027783368709, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.445199854470685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.45893264665852335, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.643095442289877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9106881339586008, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5618980018821074, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2725257611040024, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.3183213321423954, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8999593671852935, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1188108657699227, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.45214752567982136, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8567185076176291, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4394689990420806, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4777536134352067, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.0723305261941984, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.6622453131161925, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4096776005654477, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5426927258980483, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8927468693673664, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2399143987026828, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.347027783368709, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.52520364246395, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2719543907681325, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2229585228739746, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3281554759557963, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6221150906894641, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.21878977182978665, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7053004073105051, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.3097861896106804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.580893968106865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.45214752567982136, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4811504574246295, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4394689990420806, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4134858533148202, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.0723305261941984, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.623373924228545, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4096776005654477, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.202239652059666, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8927468693673664, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8931671535785051, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.347027783368709, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5241191642441854, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2719543907681325, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2229585228739746, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5788904560097201, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5618980018821074, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.006805500256412911, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.4183478917312082, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.249927638174281, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.580893968106865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.45214752567982136, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1246427768666761, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4394689990420806, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4777536134352067, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.0723305261941984, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.6622453131161925, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4096776005654477, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.852707818171403, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.35221266481617963, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3662469304211606, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.609476238586726, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4817005624749005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8165394732262, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5325798941132676, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5812662326350175, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5618980018821074, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.21878977182978665, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.1614607126751024, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2035590007350794, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5765875323306786, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.43091415711356873, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1246427768666761, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4394689990420806, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5689918129196099, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.0723305261941984, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.16853990042961886, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4541004465408005, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4579730530404413, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.35221266481617963, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8931671535785051, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.347027783368709, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4163414253260236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2719543907681325, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8487340193471575, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07548210866644411, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5618980018821074, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.21878977182978665, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.936915048366324, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9732633052230488, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2533811538230581, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5682880337355238, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.14296868694674392, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0605332396817975, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4777536134352067, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.3612604922259623, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.32591674413651517, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4681079359595631, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5426927258980483, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2339193874609036, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9485868183218126, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.2557869496812133, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4163414253260236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8165394732262, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8487340193471575, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2535487214301462, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5618980018821074, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4972011672685004, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.372640627453491, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8517049645128685, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.15255657481369778, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.45214752567982136, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.235578608771446, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0605332396817975, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.13520237210925518, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.0723305261941984, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.6622453131161925, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8007631165895335, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.261285379694884, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8874211193893187, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8931671535785051, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.549483260491563, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3878924445142653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5938508449226614, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8487340193471575, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.31489319014595607, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5618980018821074, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14856050604496285, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.063498500379323, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.3097861896106804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.580893968106865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.37296828008520144, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1246427768666761, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4394689990420806, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.45368688228184, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.0723305261941984, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.5299408535548977, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4096776005654477, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5426927258980483, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6234996485009227, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.01964841406936, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.9066632051053407, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.445199854470685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8165394732262, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8487340193471575, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7313932907990479, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5618980018821074, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4902980664219966, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.1614607126751024, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.763601202654223, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.580893968106865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.45214752567982136, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1246427768666761, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4394689990420806, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4777536134352067, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.0723305261941984, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.6622453131161925, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4096776005654477, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8204589142529228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8225594780607002, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7327414651932466, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 5.169681248115308, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10464423596215111, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0085913534630737, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4514088223628514, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3281554759557963, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5618980018821074, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2725257611040024, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.936915048366324, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.3097861896106804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6943397778618738, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9124507527359962, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.09996695406250997, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4394689990420806, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4777536134352067, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.0723305261941984, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.6622453131161925, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4096776005654477, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5426927258980483, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2339193874609036, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.01964841406936, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.609476238586726, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3878924445142653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8165394732262, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6548476806555708, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3281554759557963, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5618980018821074, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.21878977182978665, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.1614607126751024, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8306913604967059, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.580893968106865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5520595152148309, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1246427768666761, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3672642799557786, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7751572933333133, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.8589439697562278, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4931055391603417, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4096776005654477, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4579730530404413, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.35221266481617963, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.01964841406936, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.2817622381329152, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.445199854470685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8165394732262, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8487340193471575, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07548210866644411, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5618980018821074, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2725257611040024, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.1614607126751024, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.3097861896106804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.15255657481369778, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7850561822593491, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1246427768666761, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4394689990420806, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1813331822820707, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.3612604922259623, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.6622453131161925, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4096776005654477, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5426927258980483, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3057921027286893, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8931671535785051, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.347027783368709, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8072623954268924, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7097795220897134, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2229585228739746, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3281554759557963, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8896115906087821, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.21878977182978665, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.637471268772811, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.3097861896106804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.6597655755309333, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.34708143036654904, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5563907461719972, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4394689990420806, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4777536134352067, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.0723305261941984, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.16853990042961886, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4096776005654477, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5426927258980483, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2339193874609036, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8931671535785051, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.347027783368709, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4163414253260236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1091335293213604, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6344694298105702, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.11176343776369135, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4856956109330448, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.21878977182978665, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4750315391447435, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9732633052230488, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.580893968106865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.45214752567982136, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1246427768666761, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8515729814205502, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5767962052082141, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.3612604922259623, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.6622453131161925, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4096776005654477, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6236560247653811, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0015994131999694794, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.01964841406936, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.959004833444107, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.445199854470685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8165394732262, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8407439735835989, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3281554759557963, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7717308442379417, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3879555643032454, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.1614607126751024, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.3097861896106804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.580893968106865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.45214752567982136, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1246427768666761, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4394689990420806, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4777536134352067, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.0723305261941984, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.6622453131161925, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0573516741220454, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5426927258980483, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2339193874609036, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8931671535785051, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2740781847256206, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7001488833333362, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8165394732262, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8487340193471575, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07548210866644411, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.999161662084303, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.21878977182978665, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.0012177942919935, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9732633052230488, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.202341886004136, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.45214752567982136, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1246427768666761, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9037269903788626, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7151236154782106, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.3612604922259623, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.9022762395001536, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2453898720360097, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.31041462578363416, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.114076975971429, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.331167871208475, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.5632237399112627, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.547841747689633, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9906954416833798, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8639680132154077, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1404102179311804, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8107840835396178, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.08486779013059464, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5891023301590467, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.067208779363949, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.013646707172570771, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1647236444702425, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5317022671968694, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8907640001560893, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.10378898680897, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.532517138583866, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.4128243387695276, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4798855260230526, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.08017599118065544, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7547331418977217, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3445747564335628, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.681307405395636, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16773025630632676, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9906954416833798, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8639680132154077, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4097600827641927, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8107840835396178, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4266746127693901, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7449535560760099, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4337115300845746, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.09157119361453422, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.48017805125873037, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5317022671968694, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1035698146219173, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.10378898680897, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.532517138583866, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.9022762395001536, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4635992317134778, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.25625823159722283, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5141496239507385, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3445747564335628, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.5339147737791583, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11052219855024269, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9906954416833798, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1339657100024145, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.6323191831573274, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8107840835396178, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4266746127693901, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5891023301590467, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7826677290750534, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.9728382184122677, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.48017805125873037, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5317022671968694, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8907640001560893, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.9445267810179927, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.584478930550998, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.9022762395001536, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2453898720360097, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.31041462578363416, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.114076975971429, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.331167871208475, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.5632237399112627, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.44552941637689963, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9906954416833798, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8639680132154077, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1404102179311804, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8107840835396178, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.08486779013059464, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5891023301590467, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.067208779363949, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.013646707172570771, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1647236444702425, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5317022671968694, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8580266016347458, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.10378898680897, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.532517138583866, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.9022762395001536, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8616192510284585, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.08017599118065544, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.114076975971429, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.331167871208475, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.5632237399112627, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8068392775845143, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.0021923243173783, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.192498392205204, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1404102179311804, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8107840835396178, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.08486779013059464, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5891023301590467, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.067208779363949, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.09157119361453422, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3232045567854027, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.780972972223271, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8907640001560893, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3080796185522845, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.520579771158941, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.9022762395001536, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2453898720360097, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.31041462578363416, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.388198971031108, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3445747564335628, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7190428286410859, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16773025630632676, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1787243957928233, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1339657100024145, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.3889282811604997, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8107840835396178, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5801843970723066, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5965701851656625, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.918522228946562, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.9728382184122677, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.48017805125873037, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5317022671968694, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8907640001560893, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.9445267810179927, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.584478930550998, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.2247810212831225, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2453898720360097, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.08017599118065544, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.507356149824079, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.331167871208475, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.606513918939758, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.547841747689633, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9906954416833798, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8639680132154077, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1404102179311804, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8107840835396178, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2663242037900783, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7449535560760099, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9629373626389002, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.09157119361453422, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.542425013651302, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.0242971785596913, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1035698146219173, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.10378898680897, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.532517138583866, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.9022762395001536, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2453898720360097, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.08017599118065544, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5480551942274812, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.331167871208475, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.591317342471113, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8195615281745275, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8919693108868656, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8639680132154077, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.350465804934453, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.17966121532468637, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.08486779013059464, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.505397909707572, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.5307387676395616, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.09157119361453422, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1647236444702425, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5317022671968694, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1035698146219173, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.10378898680897, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.532517138583866, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.407280495271526, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2453898720360097, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.31041462578363416, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.078118843190893, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8568172016067366, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.5632237399112627, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.547841747689633, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9906954416833798, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8639680132154077, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9851452417167164, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5341349011081884, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9275096308710309, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5891023301590467, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0312067994663443, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.013646707172570771, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1647236444702425, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5317022671968694, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8907640001560893, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.10378898680897, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.532517138583866, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.9022762395001536, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1932442109610506, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5161294654209965, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.868911315003623, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.331167871208475, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3468461271490637, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6310669065113775, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0922978275266946, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.03412310297493382, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1404102179311804, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8107840835396178, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2316045621901911, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9694908244938689, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.09968128631738, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.040171983977388206, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1926909036775915, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8208165859161525, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8907640001560893, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2498423920271884, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.584478930550998, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.161439865406821, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5314362076621533, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7185432790186055, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8927468693673664, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8931671535785051, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.15287695284111344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4640290181579694, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07541232763689243, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.643095442289877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07548210866644411, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5618980018821074, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.21878977182978665, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.3352535103807273, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9732633052230488, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3712488415152753, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.012891058143199935, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9685629581183435, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.09719586671764247, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4660031424765396, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5937058710021246, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.6622453131161925, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5752766572764862, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7185432790186055, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4860668783636455, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8931671535785051, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9969254730212719, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.714708233984834, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07541232763689243, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.303986616539437, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07548210866644411, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5618980018821074, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8986786435888796, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.3352535103807273, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1067870663265857, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3712488415152753, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.012891058143199935, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3659085506960835, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.09719586671764247, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4660031424765396, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5937058710021246, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3180589266710268, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5752766572764862, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.41660810808137577, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8927468693673664, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8931671535785051, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.262490237943847, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.714708233984834, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4462618414323205, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8333445306916798, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17271658158162184, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19754959032024688, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.47706743751705133, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8574634604991378, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.267507124789389, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2198256365197542, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2008929205472439, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0985545469404217, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6116579203011598, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4660031424765396, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.4516762998018904, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.161439865406821, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5314362076621533, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7185432790186055, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8927468693673664, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2785982225185846, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.15287695284111344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.714708233984834, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4462618414323205, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6873506017338158, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07548210866644411, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04499756443755992, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.21878977182978665, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.13488312713340211, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7169434616345927, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3712488415152753, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.012891058143199935, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9166186128270201, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6116579203011598, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4660031424765396, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5937058710021246, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.161439865406821, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5314362076621533, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.26291365185480386, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6106600498842351, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1386602043723846, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.15287695284111344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4220110860628357, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07541232763689243, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.643095442289877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07548210866644411, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5618980018821074, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.21878977182978665, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.627957689294072, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.024056204731268, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3866557993225371, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.012891058143199935, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9685629581183435, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.09719586671764247, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.20747592497385348, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.75162416817031, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.6622453131161925, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5314362076621533, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.41660810808137577, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8927468693673664, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8931671535785051, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9969254730212719, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.714708233984834, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07541232763689243, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.539828953104514, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07548210866644411, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.05831902449235868, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.05355338744934507, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.3352535103807273, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9732633052230488, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5296535782483549, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2008929205472439, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0985545469404217, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.18224426329074378, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.01129699716683924, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.424105937999363, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4994705691350902, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.233009909587419, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.41660810808137577, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8927468693673664, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8931671535785051, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.35794306701306067, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4707451549081665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4462618414323205, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8333445306916798, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07548210866644411, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5618980018821074, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.21878977182978665, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.107873598888685, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7169434616345927, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3712488415152753, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.012891058143199935, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0985545469404217, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.09719586671764247, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4660031424765396, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.459723578515085, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.6622453131161925, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.10125319293597546, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7185432790186055, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0574721191352627, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8931671535785051, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.04459337284697107, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4640290181579694, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07541232763689243, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.643095442289877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.36097797112460156, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3896015927696987, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.05355338744934507, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.3352535103807273, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9732633052230488, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5296535782483549, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.012891058143199935, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9685629581183435, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2848905951621153, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4660031424765396, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5937058710021246, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.161439865406821, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5314362076621533, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5081186143407612, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8927468693673664, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5429430943185933, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5506255828751333, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4640290181579694, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07541232763689243, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.643095442289877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0322935272915559, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5618980018821074, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.21878977182978665, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.3352535103807273, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6742778147402677, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3712488415152753, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.012891058143199935, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.006271270545919028, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.09719586671764247, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3008336243829113, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5937058710021246, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.053523794008661, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5752766572764862, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.26320352851482315, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8927468693673664, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.31301888004971457, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9969254730212719, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.714708233984834, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4462618414323205, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8333445306916798, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.36097797112460156, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4389600764737672, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.05355338744934507, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.3639531267204985, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7169434616345927, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5296535782483549, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3894881575467568, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0985545469404217, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6116579203011598, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5559193009961172, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.4516762998018904, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.816984548076676, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5752766572764862, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7185432790186055, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8927468693673664, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8931671535785051, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.15287695284111344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4622756370846857, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4462618414323205, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.268828303523046, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.08965193297142823, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5618980018821074, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5777913593619347, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.107873598888685, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7169434616345927, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3712488415152753, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1963507053762342, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0985545469404217, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.09719586671764247, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8058284105356609, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.132330983928958, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.6622453131161925, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.26078584168967, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6012740927378473, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8927468693673664, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8931671535785051, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9969254730212719, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.092822269034165, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4462618414323205, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8333445306916798, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.36097797112460156, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19754959032024688, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.05355338744934507, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.107873598888685, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7169434616345927, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5296535782483549, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2008929205472439, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0985545469404217, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6116579203011598, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4660031424765396, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.006840955952469, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.1502642270947248, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.543973465801078, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.41660810808137577, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8927468693673664, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8931671535785051, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9969254730212719, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3165373410646548, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4462618414323205, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8333445306916798, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.36097797112460156, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19754959032024688, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.05355338744934507, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.501773850334408, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7169434616345927, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5296535782483549, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.20477968537454977, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2625653798420018, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6116579203011598, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4660031424765396, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.4516762998018904, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.6622453131161925, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0668935300057787, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7185432790186055, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6332168255329409, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8931671535785051, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9969254730212719, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.714708233984834, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07541232763689243, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8333445306916798, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0151694273974992, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5618980018821074, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7319469522625969, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.107873598888685, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7169434616345927, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3712488415152753, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.012891058143199935, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9685629581183435, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.20227383145219568, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4660031424765396, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.4516762998018904, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.6622453131161925, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5752766572764862, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7185432790186055, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8927468693673664, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2777984966170237, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.15287695284111344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4640290181579694, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5104743595825496, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.687633051152206, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6979051818829494, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19754959032024688, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.05355338744934507, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.3352535103807273, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7169434616345927, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5296535782483549, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2008929205472439, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0985545469404217, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6116579203011598, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4660031424765396, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5937058710021246, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.7850102856664773, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5752766572764862, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.41660810808137577, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8927468693673664, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7047608442333037, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2346920860839663, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.714708233984834, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1286475346995934, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2446642646890878, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.36097797112460156, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19754959032024688, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.05355338744934507, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6761599966391678, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7169434616345927, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5604102489724686, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3180630177153277, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5109279085798692, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6116579203011598, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4660031424765396, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.4516762998018904, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.6622453131161925, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5752766572764862, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.41660810808137577, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8927468693673664, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08815555508696327, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9969254730212719, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.714708233984834, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4462618414323205, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.202047572530701, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.36097797112460156, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.12174745307995516, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.05355338744934507, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.107873598888685, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.5920565850191633, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5296535782483549, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2008929205472439, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6212952074365234, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6116579203011598, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1922636003803203, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.4516762998018904, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.1143155769113826, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5752766572764862, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.41660810808137577, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8927468693673664, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5174340139734721, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9969254730212719, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.714708233984834, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4462618414323205, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8333445306916798, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.36097797112460156, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19754959032024688, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.05355338744934507, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.107873598888685, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7169434616345927, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7782800203688772, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2008929205472439, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0985545469404217, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6116579203011598, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4660031424765396, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.41434673440804426, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.7474512764394374, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5314362076621533, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.41660810808137577, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6076364153539371, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7940532414203592, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.15287695284111344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4640290181579694, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4462618414323205, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.643095442289877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07548210866644411, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5618980018821074, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.21878977182978665, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.129919966080963, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7169434616345927, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5296535782483549, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2008929205472439, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.28954395825827217, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6116579203011598, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5690121952905302, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5935382875546074, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.6622453131161925, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2953548320621087, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.25743655412635896, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6934464365978196, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8931671535785051, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9688050994315335, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.714708233984834, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4462618414323205, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8333445306916798, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.36097797112460156, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19754959032024688, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.05355338744934507, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.835978974993898, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2568348863864691, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.566533373643158, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2008929205472439, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0985545469404217, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6116579203011598, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4660031424765396, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.4516762998018904, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.6622453131161925, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5752766572764862, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.41660810808137577, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8927468693673664, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8931671535785051, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.21618503709283177, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.714708233984834, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4462618414323205, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.038115055145129, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.36097797112460156, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19754959032024688, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.05355338744934507, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.1051337090256093, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7169434616345927, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5296535782483549, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2008929205472439, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.559640647006873, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6116579203011598, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4660031424765396, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.0160502827755793, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.161439865406821, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1605717602833232, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7185432790186055, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8927468693673664, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8931671535785051, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.15287695284111344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9548988895737514, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07541232763689243, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.643095442289877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07548210866644411, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5618980018821074, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.179629816008885, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.3352535103807273, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1991387400454734, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3712488415152753, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.012891058143199935, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9685629581183435, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.09719586671764247, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4660031424765396, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5937058710021246, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.6622453131161925, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5752766572764862, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4201128318005542, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8927468693673664, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8931671535785051, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10070321265581927, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.714708233984834, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4462618414323205, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8333445306916798, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.36097797112460156, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19754959032024688, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.05355338744934507, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.107873598888685, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9847622720514165, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5296535782483549, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2008929205472439, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7738472152269387, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6116579203011598, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4660031424765396, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.4516762998018904, enabled: true}
species:
  - id: 17
    best_fitness: 10
    last_improved: 55
    created: 8
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037]
    representative:
      id: 9915
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.4546627607557359, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.23710013040723754, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.5683935484982547, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.17656825340970828, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.30628475181541626, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.8468356459473289, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.1404737522116966, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.27474908336904713, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.613344803849663, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.8880322362352954, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.2804613603495634, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.1796494812448335, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.24745665414118512, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.6767848535377987, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.0901026758601136, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.6423742856382524, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.25768254885318886, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.6474054106417597, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.4745670129824432, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.5417100820185832, enabled: true}
  - id: 88
    best_fitness: 5.321186376086589
    last_improved: 82
    created: 69
    members: [10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050]
    representative:
      id: 9926
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.96117795083942, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.2814755145938161, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -4.368207162887585, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.1790603934295216, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.1768106323620118, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.0015058798639852738, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.052311132205392, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.22625224120179216, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.5995464667143324, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.87282399284192, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.07439637079214273, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.3949594008993547, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.7564345847432008, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.7950352307562025, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.0024018205221013, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -3.116160170150457, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.141603623066976, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.25306083042215155, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.13328981811062468, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.30678656768631923, enabled: true}
  - id: 110
    best_fitness: 7.585676033429273
    last_improved: 90
    created: 87
    members: [10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065]
    representative:
      id: 9954
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.6622453131161925, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.4096776005654477, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.5426927258980483, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.2339193874609036, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.01964841406936, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 4.347027783368709, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.3878924445142653, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.2719543907681325, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.2342402936685701, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.3281554759557963, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.15420886252946508, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.048439609102114534, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -2.1614607126751024, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.3097861896106804, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.580893968106865, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.01714495492908158, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.6461600271537318, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.43245796139639747, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.4777536134352067, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.0723305261941984, enabled: true}
  - id: 118
    best_fitness: 1.9992068726660615
    last_improved: 97
    created: 92
    members: [10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076]
    representative:
      id: 9986
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.9022762395001536, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.2453898720360097, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.14470514928467337, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.0143371045193021, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.6124247491102728, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.89644692579122, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.6787104410066476, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.9906954416833798, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.1339657100024145, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.3889282811604997, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.8107840835396178, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.3989207426643649, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.3766191265264447, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.067208779363949, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.9890819803557798, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.48017805125873037, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.5317022671968694, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.8711506460335954, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.9445267810179927, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 3.584478930550998, enabled: true}
  - id: 123
    best_fitness: 1.6898265817498626
    last_improved: 95
    created: 94
    members: [10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9976
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.6622453131161925, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.5788572654238194, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.3440385269367567, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.5800656276276195, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.22965716091855737, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.9969254730212719, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.481311801882082, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.8623730605625073, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.8197436636305588, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.07548210866644411, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.19754959032024688, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.30628905890804325, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -2.3665237186633963, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.9732633052230488, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.3712488415152753, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.22387528217075545, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.0985545469404217, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.6457643650843763, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.3989735438523092, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 3.064889932361067, enabled: true}
  - id: 128
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10066]
    representative:
      id: 10066
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.6622453131161925, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.0573516741220454, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.5426927258980483, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.2339193874609036, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.8931671535785051, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.2740781847256206, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.7001488833333362, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.8165394732262, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.8487340193471575, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.07548210866644411, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.999161662084303, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.21878977182978665, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -3.0012177942919935, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.9732633052230488, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.202341886004136, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.45214752567982136, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.1246427768666761, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.9037269903788626, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.7151236154782106, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.3612604922259623, enabled: true}
champion:
  fitness: 10
  generation: 18
  genome:
    id: 1869
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6868740553136362, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1386809481246405, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2877894931961331, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6585196909192113, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9943398782169124, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3597353170390973, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8176806210756536, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4969052158749008, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6996921039140593, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8985873346781963, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2231040620885419, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.1989922555874919, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03705872940394081, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6936436196953184, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9118568533095719, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.34321114030400346, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6608175817216433, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9380577197511062, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.878332493331841, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4673216152718366, enabled: true}
history:
  - [0, 5.085020826831512, 0.09442244651456637, 0.5450614197704858, 0, 39, 3, 6, 20, 0]
  - [1, 5.085020826831512, 0.16248900735126795, 0.6113453918059326, 0, 100, 7, 6, 20, 0]
  - [2, 5.085020826831512, 0.14880368736713484, 0.5936854920818396, 0, 200, 4, 6, 20, 0]
  - [3, 5.085020826831512, 0.37274201960304965, 0.8277839340346188, 0, 300, 3, 6, 20, 0]
  - [4, 5.085020826831512, 0.31380590681931353, 0.7966511254465563, 0, 400, 3, 6, 20, 0]
  - [5, 5.085020826831512, 0.485663489940706, 0.9519551822993161, 0, 500, 5, 6, 20, 0]
  - [6, 8.003762125507365, 0.5818198787498716, 1.1150244160498883, 0, 642, 8, 6, 20, 0]
  - [7, 8.003762125507365, 0.6617011049072887, 1.001128544551583, 0, 700, 8, 6, 20, 0]
  - [8, 8.003762125507365, 0.6049543630425874, 1.0089401549083292, 0, 800, 6, 6, 20, 0]
  - [9, 8.003762125507365, 0.46155519109787607, 1.047535986129667, 0, 900, 8, 6, 20, 0]
  - [10, 8.003762125507365, 0.4821048733397982, 0.9955256425164392, 0, 1033, 9, 6, 20, 0]
  - [11, 8.003762125507365, 0.6913754489174141, 1.065887891003684, 0, 1100, 7, 6, 20, 0]
  - [12, 8.003762125507365, 0.5709912151323795, 1.1805486117463764, 0, 1251, 9, 6, 20, 0]
  - [13, 8.003762125507365, 0.6974478752986779, 1.0981675156858481, 0, 1300, 9, 6, 20, 0]
  - [14, 8.003762125507365, 0.5071804342972568, 1.0712861729818421, 0, 1452, 9, 6, 20, 0]
  - [15, 8.213962425691651, 0.8877755169628243, 1.474049675935319, 0, 1566, 8, 6, 20, 0]
  - [16, 8.213962425691651, 0.7116888105035747, 1.4410432268461495, 0, 1662, 6, 6, 20, 0]
  - [17, 8.220074722097227, 0.7139399467797664, 1.6037120602637969, 0, 1790, 7, 6, 20, 0]
  - [18, 10, 0.9202990610832323, 1.9493152399502807, 0, 1869, 9, 6, 20, 0]
  - [19, 10, 0.665601010757621, 1.685904770900038, 0, 1963, 6, 6, 20, 0]
  - [20, 10, 0.8080824948722536, 1.5646433570376739, 0, 2024, 7, 6, 20, 0]
  - [21, 10, 0.6690663685115245, 1.262141598032067, 0, 2120, 7, 6, 20, 0]
  - [22, 10, 0.6244245649253284, 1.2489795471618501, 0, 2200, 6, 6, 20, 0]
  - [23, 10, 0.635069675689797, 1.2886061904260555, 0, 2300, 6, 6, 20, 0]
  - [24, 10, 0.9121805621687621, 1.4607562905977602, 0, 2400, 7, 6, 20, 0]
  - [25, 10, 0.675415371691069, 1.383219002113664, 0, 2500, 7, 6, 20, 0]
  - [26, 10, 0.8937337992904838, 1.4750447499879185, 0, 2600, 9, 6, 20, 0]
  - [27, 10, 0.6728236365338724, 1.324761870376229, 0, 2700, 9, 6, 20, 0]
  - [28, 10, 0.8297802413121604, 1.6175461195872636, 0, 2800, 13, 6, 20, 0]
  - [29, 10, 1.0008872620245133, 1.9059757974207499, 0, 2900, 8, 6, 20, 0]
  - [30, 10, 0.7401314116397115, 1.4303091464612754, 0, 3000, 7, 6, 20, 0]
  - [31, 10, 0.6950504546457259, 1.3340158234757045, 0, 3100, 8, 6, 20, 0]
  - [32, 10, 0.8586212845397386, 1.4083501573282862, 0, 3200, 10, 6, 20, 0]
  - [33, 10, 0.9327639898278606, 1.8761698508449873, 0, 3300, 10, 6, 20, 0]
  - [34, 10, 0.9207271677083273, 1.7999253082568947, 0, 3400, 8, 6, 20, 0]
  - [35, 10, 0.7886213835469154, 1.4778069708602035, 0, 3500, 7, 6, 20, 0]
  - [36, 10, 0.7055241284328777, 1.5960348864291458, 0, 3600, 5, 6, 20, 0]
  - [37, 10, 0.8421897570099596, 1.7078296796849435, 0, 3700, 5, 6, 20, 0]
  - [38, 10, 0.6929410910376868, 1.6036361840885531, 0, 3800, 5, 6, 20, 0]
  - [39, 10, 0.734816601689398, 1.602940296659815, 0, 3900, 5, 6, 20, 0]
  - [40, 10, 0.734051588997277, 1.538536148873531, 0, 4000, 4, 6, 20, 0]
  - [41, 10, 0.7637899461386871, 1.5838491988471857, 0, 4100, 6, 6, 20, 0]
  - [42, 10, 0.7447702091423984, 1.6050507757930026, 0, 4200, 6, 6, 20, 0]
  - [43, 10, 0.7296459807441296, 1.6146894532702085, 0, 4300, 7, 6, 20, 0]
  - [44, 10, 0.8289284567933364, 1.6050643967417786, 0, 4400, 6, 6, 20, 0]
  - [45, 10, 1.132049749097402, 2.2889418833071757, 0, 4551, 7, 6, 20, 0]
  - [46, 9.73693264694754, 0.902341937504247, 2.141826979299444, 0, 4610, 5, 6, 20, 0]
  - [47, 9.73693264694754, 0.932824537792674, 1.8381613818224614, 0, 4700, 5, 6, 20, 0]
  - [48, 9.73693264694754, 0.882785716973422, 1.9219221410742608, 0, 4800, 6, 6, 20, 0]
  - [49, 9.73693264694754, 0.9663448625759099, 1.8950882894254675, 0, 4900, 5, 6, 20, 0]
  - [50, 9.73693264694754, 0.8573671741706264, 1.8775786510080397, 0, 5000, 8, 6, 20, 0]
  - [51, 9.73693264694754, 0.8978703598217317, 1.8059858744159272, 0, 5100, 7, 6, 20, 0]
  - [52, 9.73693264694754, 1.0100151881085195, 1.8587968469654614, 0, 5200, 8, 6, 20, 0]
  - [53, 9.73693264694754, 0.9906438462969277, 1.9114448921639204, 0, 5300, 7, 6, 20, 0]
  - [54, 9.73693264694754, 0.9576171626557275, 1.869493232512881, 0, 5400, 7, 6, 20, 0]
  - [55, 10, 1.0426644862273269, 1.9381116903323368, 0, 5545, 11, 6, 20, 0]
  - [56, 10, 1.1136111825585142, 1.8151277256729637, 0, 5615, 9, 6, 20, 0]
  - [57, 10, 0.9745546077860721, 1.822209281902322, 0, 5717, 10, 6, 20, 0]
  - [58, 10, 0.9431004628814632, 1.6461816132320255, 0, 5821, 8, 6, 20, 0]
  - [59, 10, 0.7790612281760133, 1.4809085922786693, 0, 5913, 9, 6, 20, 0]
  - [60, 10, 1.1519441940867523, 1.8214665955206837, 0, 6017, 9, 6, 20, 0]
  - [61, 10, 0.6961611376145772, 1.2977664843810655, 0, 6100, 8, 6, 20, 0]
  - [62, 10, 0.8355604596911849, 1.3186592594482407, 0, 6200, 9, 6, 20, 0]
  - [63, 10, 0.8573338708498163, 1.326056676240043, 0, 6300, 7, 6, 20, 0]
  - [64, 10, 0.770020433925212, 1.2571362245228925, 0, 6400, 8, 6, 20, 0]
  - [65, 10, 0.9485274919390162, 1.567668812734755, 0, 6500, 7, 6, 20, 0]
  - [66, 10, 0.8038750781227398, 1.604065099935386, 0, 6600, 9, 6, 20, 0]
  - [67, 10, 0.6334294560317312, 1.156342522224758, 0, 6700, 7, 6, 20, 0]
  - [68, 10, 0.661904726121253, 1.1477117309326517, 0, 6800, 8, 6, 20.01, 0.01]
  - [69, 10, 1.1034586822455288, 1.6201601019339613, 0, 6900, 7, 6, 20, 0]
  - [70, 10, 0.8856869667218171, 1.4931886607714795, 0, 7000, 8, 6, 20, 0]
  - [71, 10, 0.9188660043720961, 1.4699724225967685, 0, 7100, 9, 6, 20, 0]
  - [72, 10, 0.9503384084697033, 1.6772271028704107, 0, 7200, 8, 6, 20, 0]
  - [73, 10, 1.1892539189710707, 1.5892022034276942, 0, 7300, 9, 6, 20, 0]
  - [74, 10, 1.1094766504916027, 1.7210385097316074, 0, 7400, 12, 6, 20.01, 0.01]
  - [75, 10, 0.8652993666737488, 1.3679339706739813, 0, 7500, 11, 6, 20, 0]
  - [76, 10, 0.9273017353889328, 1.5829294069188367, 0, 7600, 9, 6, 20, 0]
  - [77, 10, 0.9592358304164229, 1.5213013391009256, 0, 7700, 7, 6, 20, 0]
  - [78, 10, 0.7993562071269221, 1.3582597975742423, 0, 7800, 7, 6, 20, 0]
  - [79, 10, 0.9040634311846825, 1.4236036427774124, 0, 7900, 8, 6, 20, 0]
  - [80, 10, 0.8143245160710593, 1.322302286052689, 0, 8000, 8, 6, 20, 0]
  - [81, 10, 0.824934865408226, 1.3835530142173345, 0, 8100, 9, 6, 20, 0]
  - [82, 10, 0.9608509183958156, 1.420730883507074, 0, 8200, 8, 6, 20, 0]
  - [83, 10, 0.9480300942196281, 1.387222791416981, 0, 8300, 8, 6, 20, 0]
  - [84, 10, 1.0570686857166043, 1.5257494425093718, 0, 8400, 11, 6, 20, 0]
  - [85, 10, 0.8359984075024797, 1.5131362571881828, 0, 8500, 11, 6, 20, 0]
  - [86, 10, 0.9397688843000634, 1.5908316368309097, 0, 8600, 7, 6, 20, 0]
  - [87, 10, 0.7190856162527943, 1.353888200368295, 0, 8700, 11, 6, 20, 0]
  - [88, 10, 0.7508114626619681, 1.3695976391525804, 0, 8800, 9, 6, 20, 0]
  - [89, 10, 0.8395438243534309, 1.7087151956403135, 0, 8900, 6, 6, 20, 0]
  - [90, 10, 0.8019867019547722, 1.4393456568303256, 0, 9000, 6, 6, 20, 0]
  - [91, 10, 0.8301103040228933, 1.3585496314427454, 0, 9100, 7, 6, 20, 0]
  - [92, 10, 0.835231254636023, 1.37600417585477, 0, 9200, 9, 6, 20, 0]
  - [93, 10, 0.7575549434563749, 1.5542569798571488, 0, 9300, 6, 6, 20.01, 0.01]
  - [94, 10, 0.6644627155146776, 1.360124847233426, 0, 9400, 10, 6, 20, 0]
  - [95, 10, 0.7344828877787494, 1.3524695337359443, 0, 9500, 7, 6, 20, 0]
  - [96, 10, 0.9533702578230919, 1.8270898681806886, 0, 9668, 7, 6, 20, 0]
  - [97, 10, 0.9832809205123921, 1.5180817404752394, 0, 9766, 7, 6, 20, 0]
  - [98, 10, 1.182952692567182, 1.902686284356554, 0, 9800, 8, 6, 20, 0]
  - [99, 10, 0.9799957292286499, 1.855242370401266, 0, 9900, 7, 6, 20, 0]
# checksum beff4c0abec0bb28
