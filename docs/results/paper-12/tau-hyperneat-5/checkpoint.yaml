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

rng: 4008710689316624983 8999182059971302942 9190490608455607120 3945780013435327956 17996528979656945866 11493973812201407310 2205478563376110494 11313814244026779778 10204720771243690732 16339433244689025691 4946748145673334608 795457878082318899 13120026470062207025 15294647762991342026 10010465832366971186 1560851394375022524 8520996057976054254 4416621668346866277 10276248845706289465 15677787176849626973 3736709008328419691 18258956419955955411 9848326776728209298 15846365391769020006 8732038022940968983 8174453498843597684 9260785977825137825 15947332324262131497 9714282805174479442 5286579059971665494 7902612691622057448 8460691361420231305 12585219959754567491 16810400456370278649 11707346320948264988 10800049999381806226 758843358601171945 6061122682959231320 6171601112199548540 13954364303088803248 5142455996176541793 7812120928107755111 861499552652039489 12377267342612257241 8549164451103917189 11768221374632888440 16892527769501764975 8155771273783491593 8057836635200874684 3091105332868864064 6322569910810213536 11499769838543786562 3163190761621464680 13264427399748630734 15177738487770987603 9224152123375643020 11186489357401329866 16698677552588773442 16162752806794160692 6789615874870206868 16486800497847745350 4451597391072181004 16889431016740369569 8453374969401482409 16838082358886137271 4426765012585793972 6555849878525027377 8810296387446668872 1372462337274496694 13433694099978478443 17367671694617753773 15205995314240417584 14673848637111467283 15610521179205542244 14783234008513151661 2168020706270712388 17513904936565571761 9813707681588093738 18216065573755071958 1498708027885013557 15904798089959209155 2896383615106127854 18196031921673005654 13951338573073610669 8593338841569130944 3065238604694682767 15989540364995598949 17957702333902722487 12265069068603809119 6654576792163116323 5778710004609512419 1921583358488770972 8706037737629346615 2766896844995344452 5085234900025219165 9547086220263610536 2743260667308758894 17345412316642299297 8708770858213945451 13023103907681953613 11162340355275328305 15986482779616295121 4939190104176064778 18416049396353732098 1302173598314114610 6370274887099264236 11884771996410981834 16377831993841242080 11623987790688210272 1113095978191388388 16487025929952004502 10231942333660760956 11057645819954660681 12561086226828875137 5491858279630742661 17776012831196447733 13782225847242403763 14440299622111399385 809459278986389571 9775947650125449291 18086054773775566223 6294484622937058617 3082396800605386937 11906094012741322727 15213719594497545300 5667957010390632030 5678968272607071551 14625043949178931176 10540615448354310177 14010954310392593744 15403844592689325691 5354359780570657715 2453943083199935530 17981565230977062097 12331170488268799462 4687945347842213595 13987345689543801039 12010904835960621662 448897772573515068 4917119953386184824 1765013447375696785 5594793919785332889 9258696535955356617 11864811163187672030 5908111863142993853 3005938882053689591 1486560389845569804 16898339927439951705 3657494076869757453 17805674288897523136 15666923328589515977 9897082764608090423 9030616978514478058 4306419620559871557 13864332532439865752 10916666970429648306 5739300158713008865 5821875869028431458 7997587580904384230 9108371694328940443 1308291105058517415 3875493323245738281 5879609500288438967 3729275856196104487 13440991947664357572 5586947749514768001 12104197766791686253 1122696511217692695 2077168765496060611 5741965540712205833 14079070233243364625 2486652508917377212 16999103635972317527 17800454412792021456 10178372265290509186 13895770595276431796 10068153603574102144 16436842537063592318 11913061857254158779 5578979531005203522 6814339078635816749 373029837434985622 3318727172185460943 2052701991804818208 8905090217539824507 7119665772600476557 3665771298829043133 6458276100030028984 12303504519101094253 10665437548209729241 11722672225885610031 13638722126196127877 8059136032411723593 2070852174481029621 7126789438765900053 15719704419195616067 443330780080824841 4632647476741374101 11488830873214056300 13081966610743201502 16237298028660744579 9300256226342122642 9555941497747068612 12301895153389698173 15803519402002641606 4409473386811091130 12735963704604814857 4057726014838722950 3852613834759767467 5802051872554806456 10081023596117694838 12030993968724387126 14955726324215675357 6564425654553088984 15210804798303019569 3640067464923350335 2613726214396418564 2096979764333487786 12151110881331690284 14713331691413320867 8816379418616596432 11542489136825599960 10825355062398562929 7471772646583843864 929221375464905606 2474856529574995109 1350543402387587097 16628752688858965926 10150310261267189754 11271353370951834486 5052052308269546176 3351305379160882744 4855452908763522887 959911553033533319 6764955857161216152 6245608580427519896 17134407703811158809 17769148301527831638 18182663422945167543 15734151139059885412 17290220775545323803 6105692830742834037 6126499963919215829 10707339836962206401 7886288165622056869 15635104694111550233 16150420869895283916 158002604402744699 17769080274142665669 14500838356811861787 1215882661333904596 10372882254991352774 8021767124574420462 5055730835421066091 17222602944067264485 9908711797274073198 12136325474726365300 5694347721836296000 13890494107470316535 2370801492510036244 13989123272096542041 14334282425942946152 9741092234671123425 8720786263190652178 6453193928888332555 12402641069271964912 15194574861666344371 2602917434526175540 4381017127332899773 16144189249909066708 12680505637403351694 11607197131415728367 16920088028372003572 2205581246264033282 8851976001854139414 11070144894271404831 1948092208709355877 11522690546930390144 17593317543856152414 12971502517727802563 12762821931562879358 4366843063695314991 3032876334290165906 1074477120249832032 14494711471572842995 13869064780354940338 11505051260096096503 9970296844833977485 8049254052875592192 16679130974838835591 12856155875173296376 17140824249988643636 7905932400348758630 175397118318952158 9250681136063741116 12349850721477232815 2663470443936580931 13784954161329394007 14019110048893785861 14821916470332503688 1164329105646148220 8439378628834469884 7870150359899161991 2419158487807864471 2669245979735179888 13647178956371423829 445771911401776470 4586150159526872926 2334026752955054094 15428703051989958988 15513517340773045545 4781959222388021616 229
next_genome_id: 10100
next_species_id: 127
threshold: 6
innovations:
  next_node: 15
  next_innovation: 32
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 9, 20], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 10, 22], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 11, 24], [2, 12, 26], [2, 14, 30], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 13, 28], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [9, 6, 21], [10, 8, 23], [11, 7, 25], [12, 5, 27], [13, 8, 29], [14, 6, 31]]
  splits: [[0, 6, 9], [1, 8, 10], [2, 5, 12], [2, 6, 14], [2, 7, 11], [3, 8, 13]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5279540666642568, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.231737740197429, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09802368912911427, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5516950886164254, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09830394116542585, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4347645350497982, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.013199933274789633, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1450986748466458, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7436452226439916, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.13869343411366, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6545822712446276, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.37837134024485386, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.8288310843693716, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5345782347287595, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7744026942030329, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.507417497382205, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 4.729066927600969, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7813626729823444, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.18689062603558604, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.3357504951248145, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6713741194311567, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.231737740197429, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5622825517132629, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.21804311787863553, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09830394116542585, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4347645350497982, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.013199933274789633, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1450986748466458, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.639942867942913, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.39975377101887655, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6545822712446276, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.25807278595674366, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.8288310843693716, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10862071230631884, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7744026942030329, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.507417497382205, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 4.729066927600969, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3750077520026576, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1820036814219439, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9455006954178335, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5279540666642568, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.231737740197429, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5622825517132629, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5516950886164254, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09830394116542585, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5835453702900459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.013199933274789633, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.598941251886282, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7436452226439916, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.13869343411366, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6545822712446276, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.37837134024485386, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.6553307801909707, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.512603647335408, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7744026942030329, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.507417497382205, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 4.729066927600969, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8621155290903157, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2991873338737881, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.3357504951248145, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.598729342687435, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.231737740197429, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3071935665553152, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.21804311787863553, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.10252223112828499, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.96017755083107, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.12575152933642467, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1450986748466458, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6322417195220553, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.39975377101887655, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9106675840188507, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.03159778122895296, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.6215131077437928, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10862071230631884, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7744026942030329, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.061057523415160464, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 4.729066927600969, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8621155290903157, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1820036814219439, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.625772138090163, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6713741194311567, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.231737740197429, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09802368912911427, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5516950886164254, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09830394116542585, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4347645350497982, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.12575152933642467, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6204492397142276, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6642679198459827, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.39975377101887655, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8449213156334443, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2666795743111885, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.6553307801909707, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5345782347287595, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7744026942030329, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.41685938971352604, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 4.373283430316684, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8621155290903157, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.24480328756764622, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.3357504951248145, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.533362068410948, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.022344545648126, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5622825517132629, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5576540881242256, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2434117158993655, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.09850698550886028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.40998059501804274, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5041453236597997, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3411471975129392, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3725777384694728, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6879369616913378, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.37837134024485386, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.6553307801909707, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.06934319598635824, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7744026942030329, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.507417497382205, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 4.729066927600969, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6056561774471414, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7325493290869907, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.3357504951248145, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1496944602276282, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6101255158934134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5622825517132629, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.21804311787863553, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.10252223112828499, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8064822350748104, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.12575152933642467, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1450986748466458, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6322417195220553, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3951376796618514, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8449213156334443, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.37837134024485386, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.6553307801909707, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.48178759562252305, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7744026942030329, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.061057523415160464, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 4.394199984459591, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8621155290903157, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1086148766074936, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.625772138090163, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5279540666642568, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.231737740197429, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09802368912911427, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5516950886164254, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09830394116542585, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4347645350497982, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.24760174466775953, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1450986748466458, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9686323335121334, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0015451471190446, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6545822712446276, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9566107210362615, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.209810662835484, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5345782347287595, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7744026942030329, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3701226286079693, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 4.729066927600969, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7813626729823444, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.943196554418545, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.55245359356312, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2357176596660655, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.231737740197429, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09802368912911427, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5516950886164254, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09830394116542585, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4347645350497982, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.013199933274789633, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1450986748466458, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7436452226439916, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.13869343411366, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6545822712446276, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.37837134024485386, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.0777752425026472, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5345782347287595, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7744026942030329, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.507417497382205, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 4.729066927600969, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5262477798486245, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.18689062603558604, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.3357504951248145, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5279540666642568, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.231737740197429, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.021964594573538207, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.13345484076929104, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09830394116542585, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8064822350748104, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2730599173062939, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1450986748466458, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7391637196108574, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.39975377101887655, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7244511113775223, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.37837134024485386, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.8288310843693716, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2611412187119533, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7744026942030329, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.061057523415160464, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 4.729066927600969, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7813626729823444, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1820036814219439, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.625772138090163, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6713741194311567, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.231737740197429, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5622825517132629, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.21804311787863553, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09830394116542585, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.211668196968069, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.12575152933642467, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.698387436528671, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7436452226439916, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.13869343411366, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8449213156334443, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8871671901766098, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.2968143627476456, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5345782347287595, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7744026942030329, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7469050654595826, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 4.900734616391798, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8621155290903157, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1820036814219439, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.3968555042911994, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6713741194311567, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.231737740197429, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10817109332642866, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.21804311787863553, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.10252223112828499, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8064822350748104, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.06707884007524495, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4822078857806749, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6322417195220553, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8664835802698798, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.18137187978799463, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6465802154789217, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.6553307801909707, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23386132535626958, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7744026942030329, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.16942500755141665, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 4.729066927600969, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8621155290903157, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1820036814219439, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.625772138090163, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0233193753621082, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7722374849316936, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5622825517132629, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.21804311787863553, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.10252223112828499, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8064822350748104, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8971533696329945, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5784788604852763, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6322417195220553, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.08435405150638509, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8449213156334443, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.37837134024485386, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.6553307801909707, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10862071230631884, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7744026942030329, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.061057523415160464, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7953064925157434, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8621155290903157, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1820036814219439, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8299953439778331, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5279540666642568, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.231737740197429, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09802368912911427, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5516950886164254, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09830394116542585, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4347645350497982, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26029142137653555, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1450986748466458, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7436452226439916, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.7122433012369114, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6545822712446276, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.37837134024485386, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.8288310843693716, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.07136913077383578, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7744026942030329, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.507417497382205, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 4.729066927600969, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7813626729823444, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.18689062603558604, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.664794782897034, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5279540666642568, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7947806942150519, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09802368912911427, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5516950886164254, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09830394116542585, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2541962683155796, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.013199933274789633, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7562487456605136, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7436452226439916, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.13869343411366, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6545822712446276, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.37837134024485386, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.2132758400495303, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5345782347287595, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7744026942030329, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5494427343820467, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 4.729066927600969, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4062293750705555, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.18689062603558604, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.3357504951248145, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6713741194311567, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9622341939499195, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7642264510264858, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.21804311787863553, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.10252223112828499, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8064822350748104, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.12575152933642467, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1450986748466458, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6322417195220553, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.49915945178787025, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8449213156334443, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.37837134024485386, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.057821155715138, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10862071230631884, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7563154280777441, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.061057523415160464, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 5.171001142573498, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8621155290903157, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7094643144217199, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.625772138090163, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6713741194311567, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2026709082952953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.48820907110070155, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.21804311787863553, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.10252223112828499, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8064822350748104, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.15335875918211472, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1450986748466458, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6322417195220553, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.39975377101887655, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8449213156334443, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.37837134024485386, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.902056227783149, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10862071230631884, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0679839148438854, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.061057523415160464, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 4.729066927600969, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8621155290903157, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1820036814219439, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.625772138090163, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.029230278894024, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0795565358439858, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8116819302390077, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.37399398641193216, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6860390498613593, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8636987609458617, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17542959493373478, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.4145793310844947, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4681994108286045, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.629129070193183, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8211919196455135, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.02377760529079942, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.219060823826997, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4613300664176746, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8830941181370922, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.746165987520658, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1664650712870284, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.25827745005888153, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.2123645825165563, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.0658147203846857, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5496492285084265, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0795565358439858, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8116819302390077, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.17588197464205402, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3993686776081699, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1907996265904637, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.45097688596190744, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.6434804291613494, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4681994108286045, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1627218570788014, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3033968606555046, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.02377760529079942, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.48673367949513346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.1562845303402981, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8830941181370922, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.746165987520658, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.45819701821680026, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.31925559459591674, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.2316017121546756, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.0658147203846857, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.029230278894024, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0795565358439858, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8116819302390077, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9097121001586297, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6860390498613593, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5078973427372881, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.45097688596190744, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.4145793310844947, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4681994108286045, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.97160065943216, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09794680886188778, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.23562814048761907, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5276830559813154, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4613300664176746, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.765469883774004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.746165987520658, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.600096673336884, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.16885008601138407, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.2123645825165563, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.0658147203846857, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.331329423466042, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5636696562495882, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8116819302390077, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8669149985278325, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08376573756633643, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.34698022194882, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.45097688596190744, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.6434804291613494, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4681994108286045, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.629129070193183, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09794680886188778, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.02377760529079942, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4751416771395265, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4613300664176746, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0696630834452954, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6234948935738693, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1185390027234976, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3304755069163988, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.2123645825165563, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8590910315841944, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.331329423466042, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5636696562495882, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6507696854773422, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.37399398641193216, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6860390498613593, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1907996265904637, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4957374253310673, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.4145793310844947, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14473704201295345, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8634640126109114, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8211919196455135, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8252713738017587, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5276830559813154, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4613300664176746, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8830941181370922, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.746165987520658, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1664650712870284, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.25827745005888153, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.2123645825165563, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.0658147203846857, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.331329423466042, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5636696562495882, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6507696854773422, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.059667879501879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3993686776081699, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1907996265904637, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.31881322717669075, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.5465081788098347, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7039363122949472, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.740111238197743, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09794680886188778, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6359119962239428, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5276830559813154, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.39059888852638747, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.694667948728728, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3728955820558395, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1185390027234976, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1086246930066781, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.2123645825165563, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.0658147203846857, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9527510653009554, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0795565358439858, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2903272996017212, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.37399398641193216, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6860390498613593, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1907996265904637, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.35252769802382156, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.6434804291613494, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4681994108286045, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.5526502422673993, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09794680886188778, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.02377760529079942, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5077488318112198, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.057508365534529204, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8830941181370922, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.903168459086553, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9941562490607783, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.25827745005888153, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3270300024131063, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.0658147203846857, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8679207436047279, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5636696562495882, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6507696854773422, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0847264587252035, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19990759912503853, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1907996265904637, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.45097688596190744, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.6434804291613494, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4681994108286045, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.740111238197743, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09794680886188778, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.23562814048761907, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2573869628250135, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4613300664176746, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.765469883774004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.746165987520658, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1185390027234976, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3304755069163988, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8396938132609784, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.0658147203846857, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.331329423466042, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0795565358439858, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8116819302390077, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0847264587252035, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6860390498613593, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7612449782162205, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17542959493373478, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.4145793310844947, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4681994108286045, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.629129070193183, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09794680886188778, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.02377760529079942, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.219060823826997, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4613300664176746, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.765469883774004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.746165987520658, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1664650712870284, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3304755069163988, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4834030282736625, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8964744954596133, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.331329423466042, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4986232236057204, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2500905182980442, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0847264587252035, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7350770123378731, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2322749298341436, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.45719790017619366, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.2758352528477044, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4681994108286045, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.629129070193183, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8211919196455135, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.22849593183876266, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3557431074846294, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4613300664176746, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8830941181370922, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.746165987520658, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.5499181375746556, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.25827745005888153, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.2123645825165563, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.0658147203846857, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0557499529137333, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.114102043373874, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6355661533957668, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5012485600267548, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.009186361803453447, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7448188358886556, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.245287088343872, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4484470835331844, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6575672925770877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.215867928946036, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0898553065768024, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.367417941571915, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3461177991491458, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3610675203185051, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7407014336348552, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.10235320803372844, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8599901439057877, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.050407862949539695, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.21152281924370975, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6013240875940147, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.277617750315923, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.114102043373874, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.698696927880545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1988241125828525, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.009186361803453447, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.152902024998115, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7016441837508665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4484470835331844, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9405329490843481, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.215867928946036, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.42890829218307136, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3068404288827196, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3461177991491458, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3689237173707973, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7673502333276334, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.10235320803372844, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8599901439057877, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5248059917398246, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1485447294461586, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.25435749149301606, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.277617750315923, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.4069689547992317, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6625284982939224, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5012485600267548, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.443449586479989, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5511348266797707, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3925390833186688, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4484470835331844, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6839912147854896, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.215867928946036, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5033052593740843, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3068404288827196, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.11207067187179928, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.19453863595663637, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.45869246377451756, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.10235320803372844, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8599901439057877, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5248059917398246, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.21152281924370975, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2121663016697214, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0557499529137333, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.197793300398769, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6355661533957668, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5012485600267548, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.009186361803453447, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.152902024998115, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.245287088343872, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4484470835331844, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6575672925770877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1044428108226845, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0898553065768024, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.367417941571915, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3461177991491458, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.15565690732209703, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6357402646635975, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.10235320803372844, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8599901439057877, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5248059917398246, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.29551255323113623, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6013240875940147, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.01133916882528263, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.114102043373874, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3204634997932685, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5012485600267548, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.05790725293893678, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.152902024998115, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3925390833186688, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5047097966749263, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9405329490843481, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.215867928946036, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.42890829218307136, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3068404288827196, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.12876397050723695, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.15565690732209703, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7673502333276334, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.10235320803372844, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8599901439057877, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5248059917398246, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.21152281924370975, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.25435749149301606, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0557499529137333, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.114102043373874, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.698696927880545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5012485600267548, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.32275020051302494, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.152902024998115, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3925390833186688, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9863558933108539, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6575672925770877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1209750771908193, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2193855548493537, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.367417941571915, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3461177991491458, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5672946903322786, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2127780895230464, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.10235320803372844, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8599901439057877, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.050407862949539695, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8048652380664467, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8486540287911069, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0557499529137333, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4690583006296472, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.698696927880545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5012485600267548, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.009186361803453447, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7448188358886556, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3925390833186688, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4484470835331844, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.044075807986409, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.215867928946036, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8548550989912853, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3068404288827196, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3461177991491458, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3610675203185051, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9010509615650255, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.10235320803372844, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7953662947989413, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5248059917398246, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9424203102520531, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.25435749149301606, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.277617750315923, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1340109957540943, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.698696927880545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5012485600267548, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4360231224213948, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.152902024998115, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8358506394313472, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4484470835331844, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9405329490843481, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.254580501865062, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2396178071873702, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.18627319641885975, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3461177991491458, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.15565690732209703, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7673502333276334, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.267496343216037, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8599901439057877, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9363848231012815, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.21152281924370975, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6960436639962485, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.277617750315923, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.03368346841392178, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6355661533957668, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8884190504225276, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.009186361803453447, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.152902024998115, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8358506394313472, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5405896329517657, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6839912147854896, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.215867928946036, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.282480453426505, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3068404288827196, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.901201448089568, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3689237173707973, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3656984635983311, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.10235320803372844, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7619827098603258, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.67032679106832, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.21152281924370975, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9928907558225659, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4483653876595405, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.33878207263317095, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.11523588459069889, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4177580267690268, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.960761596318209, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8862668025465281, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.587079407531054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1320431441391412, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5846829894515053, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2365669998361497, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.082338945116231, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8979075836062621, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.144849544157037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0445733895122506, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2050092124549363, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9042021750333995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.2623366328730263, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.5334166114992054, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5717324082659567, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2048277311429323, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.31563395857377363, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1136323182731145, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.11523588459069889, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4177580267690268, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.960761596318209, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7406830584211351, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.587079407531054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6830704174390807, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6734249034919353, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2365669998361497, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.082338945116231, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8979075836062621, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.144849544157037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.254073195043353, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9436334347192188, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9845932071820385, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.081101043208896, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.864627834186047, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5717324082659567, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9517387136899976, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4483653876595405, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2975433886885954, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.12270546787542781, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4177580267690268, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.960761596318209, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.0519221025464374, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.587079407531054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0310349113553827, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2193271043300369, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2365669998361497, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.7536849496222975, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8979075836062621, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.144849544157037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.369988522038046, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1294306846592619, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9042021750333995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5874000970884143, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.699057261663463, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2927162419755112, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2048277311429323, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4483653876595405, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.33878207263317095, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.25302472906366247, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1225580337815515, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.960761596318209, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.001642188399504, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3495329988006515, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2598357072808375, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5846829894515053, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2365669998361497, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.082338945116231, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3112298182804425, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.144849544157037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0445733895122506, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2050092124549363, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9042021750333995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9289305880056618, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9781522304898225, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5717324082659567, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2048277311429323, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07969930059967223, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.33878207263317095, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6053725678261932, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4177580267690268, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.960761596318209, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8862668025465281, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1792277956534463, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.22453838199550524, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2193271043300369, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8459340964125488, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.082338945116231, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1288220776485618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9398951231287495, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.254073195043353, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2050092124549363, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9042021750333995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.0912497941946997, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.526892953201008, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5761357562863145, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9517387136899976, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4483653876595405, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.33878207263317095, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8572803829448494, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4177580267690268, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.42370042085352255, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8862668025465281, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1439439250866652, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1320431441391412, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5846829894515053, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2365669998361497, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.082338945116231, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8979075836062621, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1513805510014874, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0445733895122506, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9436334347192188, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7031802555569684, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.2623366328730263, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.992271806224197, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5717324082659567, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9517387136899976, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4483653876595405, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2975433886885954, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14788117489582842, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1696364231729439, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7973127086151512, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2876209103944343, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1792277956534463, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4009255089503507, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6302311350580215, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2365669998361497, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.082338945116231, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8979075836062621, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.82574044654032, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0445733895122506, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.314458551801409, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9042021750333995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5874000970884143, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.427848264738949, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5717324082659567, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0543562979034706, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4483653876595405, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.33878207263317095, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.11523588459069889, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4177580267690268, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.634641537212503, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9137216643399798, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.587079407531054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4395293468610999, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.041617513660837, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2365669998361497, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.1643096257459753, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.45568344127218646, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.144849544157037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.7653320178667924, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9436334347192188, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9042021750333995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1126973093096515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.699057261663463, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2927162419755112, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9517387136899976, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.376350526913078, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2975433886885954, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14788117489582842, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4177580267690268, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.960761596318209, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8862668025465281, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1792277956534463, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.011658315772161032, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6302311350580215, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2365669998361497, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.082338945116231, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8979075836062621, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.144849544157037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6569527728814157, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2050092124549363, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9042021750333995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5874000970884143, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.526892953201008, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5717324082659567, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8276935339070288, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4483653876595405, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5261244113321095, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14788117489582842, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4177580267690268, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3972258424082575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9137216643399798, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.587079407531054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1320431441391412, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6734249034919353, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2748966171031335, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.082338945116231, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8979075836062621, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.144849544157037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9326262294962544, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2050092124549363, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9042021750333995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.3488204206889383, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.9655810757641774, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9402404434654505, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2048277311429323, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3950127751675665, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.33878207263317095, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.11523588459069889, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4177580267690268, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.960761596318209, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8862668025465281, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.587079407531054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1320431441391412, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5846829894515053, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2365669998361497, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.487340842545303, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8979075836062621, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.144849544157037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0445733895122506, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2050092124549363, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7182792798819613, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.2623366328730263, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.5334166114992054, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.029047999441032313, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9008568754590895, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6167649908596573, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2975433886885954, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.11815252042446928, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3176011764640077, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.960761596318209, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.22563008908689008, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2604382434907697, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1320431441391412, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6734249034919353, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2748966171031335, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.5522814336145347, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8979075836062621, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.144849544157037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9326262294962544, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9436334347192188, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9042021750333995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.2623366328730263, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.526892953201008, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0562789536918884, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2869924933205894, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4483653876595405, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.33878207263317095, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14788117489582842, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4177580267690268, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.960761596318209, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.46874895588874105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.587079407531054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4663546891392505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6734249034919353, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2748966171031335, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.082338945116231, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8979075836062621, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.144849544157037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3997801055729533, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3483326026960596, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6270494137306176, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.693809205474756, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 4.041132097389401, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5717324082659567, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2048277311429323, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4483653876595405, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.33878207263317095, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7306029946262923, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4177580267690268, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.960761596318209, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5320461989622802, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6137582830434134, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.22453838199550524, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5846829894515053, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2365669998361497, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.082338945116231, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8979075836062621, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.829857915435539, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0445733895122506, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2050092124549363, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9042021750333995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.5523779695221576, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.699057261663463, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5717324082659567, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2048277311429323, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35888486129738906, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.13167108006958433, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.11523588459069889, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4177580267690268, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.960761596318209, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9137216643399798, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.809035222167411, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1320431441391412, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5846829894515053, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8984958536864711, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.082338945116231, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8979075836062621, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1884299748086367, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.254073195043353, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2050092124549363, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9042021750333995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.2623366328730263, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.699057261663463, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5717324082659567, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.975342807739491, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4483653876595405, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.33878207263317095, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.11523588459069889, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4177580267690268, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.960761596318209, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9137216643399798, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.587079407531054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.22453838199550524, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2193271043300369, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2365669998361497, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.082338945116231, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8979075836062621, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.144849544157037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.859882419361424, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2050092124549363, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9042021750333995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.2623366328730263, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.699057261663463, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5717324082659567, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2048277311429323, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.25026565854450034, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5382529600614887, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14788117489582842, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6258824904550957, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2278671430494243, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8862668025465281, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.587079407531054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1320431441391412, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6734249034919353, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2748966171031335, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.077365192300683, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8979075836062621, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.144849544157037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9326262294962544, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9436334347192188, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9042021750333995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.993593003144249, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 4.127162943823757, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.02834698932333668, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9517387136899976, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.473513492701181, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7287019094789717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.04026161750132627, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6272961102541508, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4583292375179073, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9176615664776298, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4102704557996373, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2379680420738562, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.31357974551297646, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6651529598990161, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.288771890943508, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2993569250066628, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.3996856702223592, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4000103932230967, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0603064165877205, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2492461579912701, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.7358981940895264, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3162382370283754, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9272419147133323, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.4798826132004512, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.473513492701181, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2731274831550177, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.04026161750132627, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6272961102541508, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4644249697255183, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9508753941630186, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3687694608892877, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2984885371904597, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5217248728609365, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6651529598990161, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7432277736662456, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.020271732115629104, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.3996856702223592, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2742845845843577, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3456430576613825, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2492461579912701, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.3298259505304415, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3162382370283754, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9272419147133323, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.8176732251535155, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.473513492701181, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3295370585327725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15235036043692918, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6272961102541508, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4644249697255183, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.526606343235233, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9674877987570334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2984885371904597, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4908705511414274, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6651529598990161, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7432277736662456, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2993569250066628, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.3996856702223592, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5375528800580998, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2882675960052794, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2492461579912701, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.3298259505304415, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.29240056559616306, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6529316850394018, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1418931360572797, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.473513492701181, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7287019094789717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15235036043692918, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6272961102541508, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6927330008732342, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9176615664776298, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.51030658715043, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2984885371904597, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.10723392526260156, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6651529598990161, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.11193647221457592, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.29168039970565596, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.3996856702223592, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4000103932230967, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.4583338094685687, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2492461579912701, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.7358981940895264, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.08361078212502998, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9272419147133323, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.4798826132004512, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.473513492701181, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3295370585327725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15235036043692918, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6272961102541508, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4644249697255183, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.526606343235233, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3687694608892877, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2984885371904597, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.03044407102478619, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6651529598990161, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7432277736662456, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.029507974184443897, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.3996856702223592, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5375528800580998, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.947479646169157, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2492461579912701, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.627930384070288, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.29240056559616306, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6529316850394018, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1418931360572797, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.473513492701181, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4107133946750046, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.04026161750132627, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6272961102541508, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4583292375179073, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5552177858691416, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0689292896486293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2379680420738562, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06516641275978638, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6006357991781914, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.288771890943508, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5761796046201646, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.3996856702223592, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4000103932230967, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0603064165877205, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2492461579912701, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.7358981940895264, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3162382370283754, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9272419147133323, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7929888949888668, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.473513492701181, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7287019094789717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.04026161750132627, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6272961102541508, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4583292375179073, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1471976475493335, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4102704557996373, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2379680420738562, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.277711307344275, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6651529598990161, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.0485266262657067, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2993569250066628, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.3996856702223592, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4000103932230967, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0603064165877205, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2421025884515164, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.0083534048277105, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3162382370283754, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9204972586052417, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.4798826132004512, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.395476390973276, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7287019094789717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.04026161750132627, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1868768287157292, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1658635814519878, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9091870858210742, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4102704557996373, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2379680420738562, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.31357974551297646, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6651529598990161, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8155685737587788, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0013233086502846, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9882834421204576, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5627036931419327, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0603064165877205, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2492461579912701, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.7358981940895264, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3162382370283754, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9847067296226032, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.0573924528246517, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.473513492701181, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3295370585327725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15235036043692918, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6272961102541508, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4644249697255183, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.526606343235233, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3687694608892877, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16847797610675724, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6555440227984808, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6651529598990161, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7432277736662456, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2993569250066628, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.277123742918107, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5375528800580998, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3278911812091447, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2492461579912701, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.9785430733738987, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4254680568599947, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6529316850394018, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1418931360572797, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.473513492701181, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3295370585327725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15235036043692918, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6272961102541508, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4644249697255183, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.526606343235233, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3092065736082392, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2984885371904597, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.09762735193676025, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.05426632185949598, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7432277736662456, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2993569250066628, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9271290621432056, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5375528800580998, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3278911812091447, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2492461579912701, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.3298259505304415, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.29240056559616306, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6529316850394018, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1418931360572797, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.473513492701181, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7287019094789717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.04026161750132627, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6272961102541508, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4583292375179073, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9176615664776298, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1269109299547333, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2379680420738562, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.31357974551297646, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6651529598990161, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.0808513366767767, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.019777548249583554, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.3996856702223592, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6816931331336682, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0603064165877205, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3060152940042381, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.7358981940895264, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.28603418762562727, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9308894113187829, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.4798826132004512, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.473513492701181, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7287019094789717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15235036043692918, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8967734091895061, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4644249697255183, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9176615664776298, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4102704557996373, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2984885371904597, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.46924376298483816, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6651529598990161, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7432277736662456, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2993569250066628, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.3996856702223592, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5375528800580998, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8961399731136002, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0531947015650351, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.4093096015419464, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3162382370283754, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6011147941663761, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.4798826132004512, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.473513492701181, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7287019094789717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.04026161750132627, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6272961102541508, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7148937976349217, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9176615664776298, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4102704557996373, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2379680420738562, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.31357974551297646, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6651529598990161, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.288771890943508, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2773562784395457, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.3996856702223592, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4000103932230967, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3034678452554855, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2492461579912701, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.7358981940895264, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3162382370283754, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9272419147133323, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.9928299196616166, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.521843809684219, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3295370585327725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15235036043692918, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6272961102541508, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4644249697255183, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.526606343235233, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3687694608892877, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2984885371904597, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.03044407102478619, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6651529598990161, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7432277736662456, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.923420622228584, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.3996856702223592, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5375528800580998, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9996642602449974, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4815587518141382, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.5909920398603816, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.30717011433233793, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6529316850394018, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1418931360572797, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1101850525240184, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2496254736279013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.72794262787436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5815478190181853, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.02618955866465167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8948263486202623, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22331642111897254, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.019671711469875175, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4291958312380437, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6865162753509948, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7200135545237868, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.29606295556326856, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3858958973572616, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.692285610298702, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4064190250687182, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09617556526573745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7558427678883645, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.316612904920392, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.009627363599301608, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.701375451199455, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1101850525240184, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2496254736279013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.72794262787436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7931979883363562, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.02618955866465167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8948263486202623, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1416219331011042, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.019671711469875175, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4291958312380437, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0466870726342132, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.013401570973281, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3137902798277834, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0665641734313653, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.4914784169460544, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6837446257456605, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3230558295369786, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.614081448305474, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.316612904920392, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6734257566333277, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.568188965154016, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3443576902844643, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2496254736279013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.72794262787436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5815478190181853, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.02618955866465167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8948263486202623, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1416219331011042, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.30899334418245933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8130195469699517, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8532116082814953, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.013401570973281, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.29606295556326856, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6253774839091067, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.692285610298702, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4064190250687182, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09617556526573745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7558427678883645, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.316612904920392, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.009627363599301608, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.701375451199455, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1101850525240184, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2496254736279013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6297463939736907, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7184199629042707, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.02618955866465167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8948263486202623, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1416219331011042, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.019671711469875175, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4291958312380437, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6865162753509948, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.013401570973281, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.29606295556326856, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4438078537889698, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.4914784169460544, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.48391246638331165, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3230558295369786, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6606779295887667, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.316612904920392, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5883988090752181, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3524469676018736, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4076875673881615, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.279284781569952, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.72794262787436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5815478190181853, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.061255445085746985, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7736600016589161, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22331642111897254, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.019671711469875175, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4291958312380437, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3885228709016879, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7200135545237868, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.29606295556326856, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3858958973572616, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.692285610298702, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.079768278135488, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09617556526573745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6615389834534007, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.316612904920392, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6734257566333277, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7131439476623509, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1101850525240184, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.45224625672178, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.11614716181201667, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5815478190181853, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.02618955866465167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0836778128632547, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1416219331011042, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.019671711469875175, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4291958312380437, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6865162753509948, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.013401570973281, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7449060537647105, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6897358403110778, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.4914784169460544, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4064190250687182, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3230558295369786, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.614081448305474, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.316612904920392, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6734257566333277, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3524469676018736, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.875854366869268, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2496254736279013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3955644762030809, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5815478190181853, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.02618955866465167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8948263486202623, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22331642111897254, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.019671711469875175, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.3607558000095095, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.45411798186949626, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.013401570973281, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7288654614847858, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3891820732227838, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.239509927308698, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4064190250687182, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3230558295369786, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7558427678883645, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8267523024222359, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6734257566333277, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3524469676018736, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4211698458118605, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.389386165793278, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.645341602270727, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3332244734306538, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2829032256809625, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.005149945983365212, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1991196466202487, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4393164511193912, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2864516577737923, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.66747360701836, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4722493089383678, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.37837134024485386, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.558373398528792, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5345782347287595, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4554603871893983, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.46392173400088, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3452202874873178, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3032758046093689, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7891705481467971, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.447438444578806, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4211698458118605, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.2247606646744744, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.645341602270727, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3332244734306538, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2829032256809625, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.005149945983365212, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1991196466202487, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.44401219155607397, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4712593294647913, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.782629261336404, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4722493089383678, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.29486838874798826, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8696648400549051, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7540249435487754, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4554603871893983, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.46392173400088, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3452202874873178, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1256631404787831, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2814312809269017, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.351687264269941, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4211698458118605, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.5562188382641775, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.38401623812802854, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3332244734306538, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2829032256809625, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.005149945983365212, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2045257789615949, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.44401219155607397, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8720079079923888, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.060799439529391, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4302099932779073, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.29486838874798826, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.558373398528792, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7540249435487754, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4554603871893983, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.46392173400088, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7682480759134505, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3045989323397256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7891705481467971, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.447438444578806, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9943032818236577, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5000051025599914, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5709869104405165, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3332244734306538, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0965462703604776, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9005820682983809, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1991196466202487, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.21930753814863224, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2864516577737923, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9765746793983987, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4722493089383678, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.37837134024485386, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.558373398528792, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.10412740136034804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4031654854918754, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1256842833847058, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3452202874873178, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3032758046093689, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7891705481467971, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.4928859229996627, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3215187848250463, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.389386165793278, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.25751255889950403, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3332244734306538, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.03338744763446355, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8216374828167268, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7417419356521662, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.17641071040813555, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2864516577737923, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.66747360701836, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.06220047652143501, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.37837134024485386, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8113894360651206, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.344922694597563, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4554603871893983, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4881058483388484, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9033224920961715, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3032758046093689, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7891705481467971, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.3424143086399725, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.500669353209981, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9227589413383193, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2321922375778976, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7903230137317545, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5745919857876725, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2334182279124397, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1158911615124765, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.23144513396044364, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2864516577737923, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.1220352127800233, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6929260185875947, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.450169840214967, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.004039064585822594, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0403299391199394, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4554603871893983, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.46392173400088, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3452202874873178, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3032758046093689, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7891705481467971, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6919524086299045, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4211698458118605, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.389386165793278, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.645341602270727, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3332244734306538, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2829032256809625, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.005149945983365212, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.839179169759709, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.44401219155607397, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8720079079923888, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.9295511490822266, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3910089899477669, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6244830261284445, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.558373398528792, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7540249435487754, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4554603871893983, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.46392173400088, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3452202874873178, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2868788849124089, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7891705481467971, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.117148419954494, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4211698458118605, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.251193500576931, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6111984107086255, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3018150764918319, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6897083101182104, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.005149945983365212, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1991196466202487, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2802062774162446, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.556070582658783, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.66747360701836, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6957363270428775, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3262720589657447, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.681601258127943, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6347513981409763, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4554603871893983, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.46392173400088, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3452202874873178, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3032758046093689, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6298035507436242, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.22833384518039, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4211698458118605, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.2247606646744744, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2321922375778976, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3332244734306538, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5745919857876725, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.005149945983365212, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.435762096997612, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.20702312256642208, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2864516577737923, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.782629261336404, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5482674722189723, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.29486838874798826, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.10651668470042608, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0403299391199394, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4554603871893983, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.46392173400088, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3452202874873178, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1256631404787831, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7891705481467971, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.447438444578806, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4211698458118605, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11727638165175436, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.12291262433336028, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7903230137317545, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5745919857876725, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.005149945983365212, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1991196466202487, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.20702312256642208, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2864516577737923, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.5062623972680753, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4722493089383678, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1613600431571467, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8113894360651206, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0403299391199394, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4554603871893983, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.207894817459741, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1822301847972598, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.101581367146483, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7891705481467971, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.447438444578806, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.39250938841977234, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0012998860374616, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8981033978671831, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2010573595800831, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09830394116542585, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1873075346840252, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.20868999241878883, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.785792514518278, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0833485397502098, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0990105485839488, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9980502895858803, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.40721422789133205, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.380619655445644, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.33321819199165903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.007970335153290153, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.526561350430152, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.30394660861759615, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8795811109232954, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.42767472690383335, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.625772138090163, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.39250938841977234, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.231737740197429, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9237696473334135, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8041155257923969, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09830394116542585, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4347645350497982, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.20868999241878883, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5948232024531038, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0833485397502098, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1529288043212798, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7451156560751724, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.37837134024485386, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.380619655445644, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.017940128550391565, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.328012255776224, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.526561350430152, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.30394660861759615, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.6081161048991706, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4204748575831734, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.2191579350069066, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.39250938841977234, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.231737740197429, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8981033978671831, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.27947602055356136, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.004679010905720232, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4347645350497982, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.20868999241878883, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5948232024531038, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0833485397502098, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2122011433434154, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9980502895858803, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.37837134024485386, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.380619655445644, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.33321819199165903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7744026942030329, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.526561350430152, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.30394660861759615, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.1842511875125004, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7120426506581492, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.625772138090163, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.003695015556921, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.231737740197429, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2032675619453035, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7649289878898419, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09830394116542585, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4347645350497982, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.20868999241878883, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5948232024531038, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0833485397502098, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0990105485839488, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9980502895858803, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.37837134024485386, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.380619655445644, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.33321819199165903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7744026942030329, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.526561350430152, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.009794282145543898, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.1842511875125004, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2526648204999536, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.625772138090163, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7106595931826958, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6643560109583645, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.235248804767029, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2010573595800831, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5409115044970844, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.765605334886279, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.20868999241878883, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5948232024531038, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0833485397502098, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.063634522946502, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.11519326774669592, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.37837134024485386, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.380619655445644, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.33321819199165903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7744026942030329, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.526561350430152, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8326344084718154, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.440036351321971, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.23109183494995394, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.625772138090163, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4483653876595405, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6192408476948992, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14788117489582842, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4177580267690268, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9384122681668838, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5773340154346998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6077446026134181, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8137930855645024, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5525214622037429, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2748966171031335, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.947060808097345, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8648104830433079, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9459746875987055, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0445733895122506, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.39223415465031886, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9042021750333995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.541661000107287, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.6933819623391453, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.26526471545448677, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1666655094736047, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3913522589279499, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6192408476948992, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14788117489582842, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4177580267690268, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6650333272909514, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5773340154346998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.587079407531054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9791372221316699, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5525214622037429, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7302410993146908, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.947060808097345, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8648104830433079, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9459746875987055, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6619608649113857, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.42908318521304856, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9042021750333995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.541661000107287, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.105271782666497, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2644249646523036, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1666655094736047, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9331705537984369, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6192408476948992, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14788117489582842, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4177580267690268, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6650333272909514, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5773340154346998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.455043437543613, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8137930855645024, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5525214622037429, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5640630067357748, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.947060808097345, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8648104830433079, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9459746875987055, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0445733895122506, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.39223415465031886, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9042021750333995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.541661000107287, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 4.268859331710372, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2644249646523036, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2235516334966567, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4483653876595405, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6192408476948992, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14788117489582842, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4177580267690268, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9281623226248141, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.247092511890202, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.587079407531054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.711861508837872, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.598024663590126, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2748966171031335, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.947060808097345, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.5634250014243594, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9459746875987055, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6417509784297653, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.39223415465031886, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9042021750333995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.5319090363076304, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.092014299345435, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2644249646523036, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.09575001885419589, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4483653876595405, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6192408476948992, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14788117489582842, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4177580267690268, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6650333272909514, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5773340154346998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.587079407531054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8137930855645024, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7457311793199792, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9893570197595314, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.947060808097345, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8648104830433079, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9459746875987055, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.454578483978102, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.39223415465031886, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9042021750333995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.541661000107287, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.105271782666497, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7714710470774307, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.10936643902950866, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4483653876595405, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6192408476948992, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14788117489582842, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4177580267690268, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6650333272909514, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5773340154346998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.587079407531054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8137930855645024, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5525214622037429, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2748966171031335, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.947060808097345, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8648104830433079, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9459746875987055, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0445733895122506, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6124724657042634, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3787610593677525, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.541661000107287, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.105271782666497, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2644249646523036, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1666655094736047, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4483653876595405, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6192408476948992, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.115479609929898, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0313661024712697, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4571433874568478, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.665635348915195, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.587079407531054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8137930855645024, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5525214622037429, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2748966171031335, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7965782673434387, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8648104830433079, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.45341942457597706, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0445733895122506, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.39223415465031886, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9042021750333995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.757246536760862, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.2873474407313705, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2644249646523036, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.23117831854554044, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4483653876595405, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6192408476948992, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3621353840779775, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.288245354427611, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6650333272909514, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6924120326943513, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.587079407531054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8137930855645024, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5525214622037429, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2748966171031335, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.0458635738485023, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.0255083521806063, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9459746875987055, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0445733895122506, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.39223415465031886, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9042021750333995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.541661000107287, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.105271782666497, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.28103109401920295, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1666655094736047, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4483653876595405, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6192408476948992, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14788117489582842, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4177580267690268, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6650333272909514, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5773340154346998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8253116911212025, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.32127790402758927, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5525214622037429, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2748966171031335, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.947060808097345, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8648104830433079, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9459746875987055, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6939719921047367, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.39223415465031886, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9042021750333995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.541661000107287, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.105271782666497, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2644249646523036, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1666655094736047, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7525860803933795, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.31413521818450557, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14788117489582842, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4177580267690268, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6650333272909514, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5773340154346998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.587079407531054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8137930855645024, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.41088256819370017, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2748966171031335, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.4662052639124834, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8648104830433079, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2733344842500609, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0445733895122506, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.39223415465031886, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9042021750333995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.541661000107287, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.105271782666497, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2644249646523036, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1666655094736047, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4483653876595405, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6192408476948992, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2836472983260683, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4177580267690268, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0733059444140194, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5773340154346998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0600534340689867, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8137930855645024, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5525214622037429, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2748966171031335, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.947060808097345, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8648104830433079, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9459746875987055, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0445733895122506, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.39223415465031886, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9042021750333995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.541661000107287, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.105271782666497, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.038216906804378475, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1666655094736047, enabled: true}
species:
  - id: 81
    best_fitness: 10
    last_improved: 83
    created: 62
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10013, 10014, 10015, 10016, 10087]
    representative:
      id: 9900
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.5279540666642568, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.231737740197429, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.09802368912911427, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.5516950886164254, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.09830394116542585, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.4347645350497982, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.013199933274789633, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.1450986748466458, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.7436452226439916, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.13869343411366, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.6545822712446276, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.37837134024485386, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -2.8288310843693716, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.5345782347287595, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.7744026942030329, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.507417497382205, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 4.729066927600969, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.7813626729823444, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.18689062603558604, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 3.3357504951248145, enabled: true}
  - id: 86
    best_fitness: 9.884130331241126
    last_improved: 95
    created: 66
    members: [10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026]
    representative:
      id: 9912
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.029230278894024, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.0795565358439858, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.8116819302390077, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.37399398641193216, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.6860390498613593, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.8636987609458617, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.17542959493373478, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -3.4145793310844947, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.4681994108286045, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.629129070193183, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.8211919196455135, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.02377760529079942, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.219060823826997, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.4613300664176746, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.8830941181370922, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.746165987520658, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 2.1664650712870284, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.25827745005888153, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.2123645825165563, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.0658147203846857, enabled: true}
  - id: 105
    best_fitness: 10
    last_improved: 94
    created: 80
    members: [10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035]
    representative:
      id: 9931
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.277617750315923, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.4136153104602263, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.6355661533957668, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.5012485600267548, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.009186361803453447, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -3.152902024998115, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.8358506394313472, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.4484470835331844, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.6839912147854896, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.215867928946036, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.0898553065768024, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.3068404288827196, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.3461177991491458, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.3689237173707973, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.45869246377451756, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.10235320803372844, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.8599901439057877, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.050407862949539695, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.21152281924370975, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.2121663016697214, enabled: true}
  - id: 112
    best_fitness: 10
    last_improved: 94
    created: 82
    members: [10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10089, 10090, 10091, 10092, 10093, 10094, 10096, 10097, 10098, 10099]
    representative:
      id: 9936
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.4483653876595405, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.33878207263317095, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.11523588459069889, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.4177580267690268, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.960761596318209, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.8862668025465281, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.587079407531054, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.1320431441391412, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.5846829894515053, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.2365669998361497, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -3.082338945116231, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.8979075836062621, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.144849544157037, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.0445733895122506, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.2050092124549363, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.9042021750333995, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 2.2623366328730263, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.5334166114992054, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.5717324082659567, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.2048277311429323, enabled: true}
  - id: 115
    best_fitness: 8.375803246125079
    last_improved: 98
    created: 84
    members: [10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066]
    representative:
      id: 9957
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 3.473513492701181, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.7287019094789717, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.04026161750132627, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.6272961102541508, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.4583292375179073, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.9176615664776298, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.4102704557996373, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.2379680420738562, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.31357974551297646, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.6651529598990161, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.288771890943508, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.2993569250066628, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -2.3996856702223592, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.4000103932230967, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.0603064165877205, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.2492461579912701, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 2.7358981940895264, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.3162382370283754, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.9272419147133323, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.4798826132004512, enabled: true}
  - id: 116
    best_fitness: 10
    last_improved: 86
    created: 85
    members: [10067, 10068, 10069, 10070, 10071, 10072, 10073]
    representative:
      id: 9970
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.9536768152172517, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.523977111870227, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.7161892123076794, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.785632881991848, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.16748605758212481, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.6185848167843937, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.1416219331011042, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.47808936086401366, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.0038099707728887, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.6865162753509948, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.6399882156610586, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.29606295556326856, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.37193019828824375, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 4.176597672005769, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.4064190250687182, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.30386332472023075, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.7558427678883645, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -2.68525241176111, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.009627363599301608, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.3524469676018736, enabled: true}
  - id: 117
    best_fitness: 10
    last_improved: 93
    created: 87
    members: [10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083]
    representative:
      id: 9992
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.1267510677133354, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.1015061549508927, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.645341602270727, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.020880151743408737, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.3458680358008523, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.005149945983365212, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.1991196466202487, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.20702312256642208, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.2864516577737923, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -3.66747360701836, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.4722493089383678, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.37837134024485386, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.4988391942211652, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.5345782347287595, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.08755831917978224, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.9536082806359305, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.3452202874873178, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.3032758046093689, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.7891705481467971, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 4.5592201155550605, enabled: true}
  - id: 125
    best_fitness: 1.9949545455386808
    last_improved: 99
    created: 98
    members: [10012, 10084, 10085, 10086, 10088]
    representative:
      id: 9910
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.39250938841977234, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.231737740197429, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.8981033978671831, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.2010573595800831, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.09830394116542585, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.4347645350497982, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.20868999241878883, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.5948232024531038, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.0833485397502098, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.0990105485839488, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.9980502895858803, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.37837134024485386, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -4.380619655445644, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.33321819199165903, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.7744026942030329, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.526561350430152, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.30394660861759615, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -2.1842511875125004, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.23109183494995394, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 3.625772138090163, enabled: true}
  - id: 126
    best_fitness: 5.127409738375236
    last_improved: 99
    created: 99
    members: [10095]
    representative:
      id: 9954
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.4483653876595405, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.5382529600614887, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.14788117489582842, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.7681150444960035, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.0213829607656029, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.8213367410314345, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 2.1792277956534463, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.7465611488351456, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.6302311350580215, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.2748966171031335, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.5471414778943531, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.1171693258367665, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.6827309401783481, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.0445733895122506, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.2050092124549363, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.9042021750333995, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 2.1263602866184317, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.7262372040144824, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.16376934931231113, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.13329037604194705, enabled: true}
champion:
  fitness: 10
  generation: 0
  genome:
    id: 77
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
      - {innovation: 0, source: 0, target: 5, weight: 0.14808306230341328, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5116859216838241, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9783522321817062, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5815478190181853, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.02618955866465167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2283955062681522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26948731293024175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8167525591906513, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9491187232658536, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5526945653565665, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0033079737814767363, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9163317872871195, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.16529714022441633, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6945543932296137, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09617556526573745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6944833968777868, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9149479684112634, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8786478928703769, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6749136867614325, enabled: true}
history:
  - [0, 10, 0.18506286797234137, 1.1694555610391566, 0, 77, 4, 6, 20, 0]
  - [1, 10, 0.14238385878299353, 1.0300646315721123, 0, 100, 5, 6, 20, 0]
  - [2, 10, 0.14585823962602673, 1.01429709953988, 0, 200, 4, 6, 20, 0]
  - [3, 10, 0.11720968033358516, 0.998218824657846, 0, 300, 5, 6, 20, 0]
  - [4, 10, 0.25453988023455576, 1.3310769899810082, 0, 400, 6, 6, 20, 0]
  - [5, 10, 0.35796920201608723, 1.4946710649894188, 0, 500, 4, 6, 20, 0]
  - [6, 10, 0.4799914718862038, 1.5573641861183438, 0, 600, 6, 6, 20, 0]
  - [7, 9.999992491273249, 0.7543005915262778, 2.000958220919062, 0, 757, 4, 6, 20, 0]
  - [8, 9.999992491273249, 1.0411243305544127, 1.9880065900560149, 0, 800, 5, 6, 20, 0]
  - [9, 9.999992491273249, 0.8289822447877433, 1.7823684117023932, 0, 900, 4, 6, 20, 0]
  - [10, 9.999992491273249, 0.7785590674674367, 1.6801536509162873, 0, 1000, 7, 6, 20, 0]
  - [11, 9.999992491273249, 0.9382909147911248, 1.8783894262406304, 0, 1100, 6, 6, 20, 0]
  - [12, 9.999992491273249, 1.4223561955656896, 2.568134905819989, 0, 1200, 9, 6, 20, 0]
  - [13, 9.999992491273249, 2.295663127189401, 3.041652203884473, 0, 1300, 6, 6, 20, 0]
  - [14, 10, 2.020363383801744, 3.088864759123666, 0, 1482, 7, 6, 20, 0]
  - [15, 10, 1.5873065772395276, 2.674114302020716, 0, 1500, 4, 6, 20, 0]
  - [16, 10, 1.1705622813221062, 2.2619607532554022, 0, 1600, 5, 6, 20, 0]
  - [17, 10, 1.68727875637031, 2.511835662479395, 0, 1700, 5, 6, 20, 0]
  - [18, 10, 1.6072589484366933, 2.640410802140507, 0, 1800, 7, 6, 20, 0]
  - [19, 10, 1.9097519553198126, 2.824611198164074, 0, 1900, 5, 6, 20, 0]
  - [20, 10, 2.0443751245200774, 3.058341976844622, 0, 2000, 6, 6, 20, 0]
  - [21, 10, 1.9834781402690234, 2.9917807925321873, 0, 2100, 5, 6, 20, 0]
  - [22, 10, 2.0779757560024303, 3.0806633289304775, 0, 2200, 5, 6, 20, 0]
  - [23, 10, 2.511123195075682, 3.1455773099278117, 0, 2300, 6, 6, 20, 0]
  - [24, 10, 2.2495189413371937, 3.112070805791328, 0, 2400, 5, 6, 20, 0]
  - [25, 10, 1.6087968810880489, 2.8496611707721384, 0, 2500, 8, 6, 20.01, 0.01]
  - [26, 10, 2.6185725603212897, 3.5756093536609597, 0, 2600, 6, 6, 20, 0]
  - [27, 10, 1.8059307611860154, 2.776736534497998, 0, 2700, 6, 6, 20, 0]
  - [28, 10, 1.7734228038471214, 2.7777163663256736, 0, 2800, 6, 6, 20, 0]
  - [29, 10, 2.004555627469643, 2.8536431141612817, 0, 2900, 9, 6, 20, 0]
  - [30, 10, 1.7270930212730187, 2.9978251349764102, 0, 3000, 9, 6, 20, 0]
  - [31, 10, 2.00730002768523, 2.9714675747958177, 0, 3100, 8, 6, 20, 0]
  - [32, 10, 1.8655733282570792, 2.645289117884995, 0, 3200, 8, 6, 20, 0]
  - [33, 10, 1.6393184700999663, 2.6141448989762486, 0, 3300, 10, 6, 20, 0]
  - [34, 10, 1.5533639992170762, 2.611958143852934, 0, 3400, 7, 6, 20, 0]
  - [35, 10, 2.124237767098219, 2.9650634937461544, 0, 3500, 8, 6, 20, 0]
  - [36, 10, 2.1028827817003117, 2.8776821033861992, 0, 3600, 8, 6, 20, 0]
  - [37, 10, 1.9462057363337193, 2.8989615148949834, 0, 3700, 6, 6, 20, 0]
  - [38, 10, 1.828379613592076, 3.0221210570555628, 0, 3800, 5, 6, 20, 0]
  - [39, 10, 2.0761982684847142, 2.9545545289561246, 0, 3900, 7, 6, 20, 0]
  - [40, 10, 1.682620976752354, 2.4387518114542663, 0, 4000, 6, 6, 20, 0]
  - [41, 10, 2.0444802552070724, 2.690217357956841, 0, 4100, 6, 6, 20, 0]
  - [42, 10, 1.673583383722554, 2.5808736540433213, 0, 4200, 9, 6, 20, 0]
  - [43, 10, 2.11443959653585, 2.7592132361981636, 0, 4300, 9, 6, 20, 0]
  - [44, 10, 1.5760868487480693, 2.4855251361699886, 0, 4400, 9, 6, 20, 0]
  - [45, 10, 1.8505575520513835, 2.631597049293884, 0, 4500, 11, 6, 20.01, 0.01]
  - [46, 10, 2.0565448512302784, 2.5942530901348246, 0, 4600, 9, 6, 20, 0]
  - [47, 10, 1.5640115584299337, 2.4732691837829544, 0, 4700, 10, 6, 20, 0]
  - [48, 10, 1.669436753258492, 2.4807974617293986, 0, 4800, 7, 6, 20.01, 0.01]
  - [49, 10, 1.6835275890752204, 2.483234708017699, 0, 4900, 6, 6, 20, 0]
  - [50, 10, 1.582380830291464, 2.3624741376521823, 0, 5000, 6, 6, 20, 0]
  - [51, 10, 1.470552943720051, 2.233369701897239, 0, 5100, 9, 6, 20, 0]
  - [52, 10, 2.1184495399644394, 2.7270950076971414, 0, 5200, 9, 6, 20, 0]
  - [53, 10, 1.9816994910654868, 2.9101720638637683, 0, 5300, 8, 6, 20, 0]
  - [54, 10, 2.1447580501631096, 2.975508797711849, 0, 5400, 8, 6, 20, 0]
  - [55, 10, 2.1525363259049453, 2.933776573142399, 0, 5500, 7, 6, 20, 0]
  - [56, 10, 2.242381690775433, 2.9205665735394923, 0, 5600, 6, 6, 20, 0]
  - [57, 10, 2.0864145771603013, 2.945887042058636, 0, 5700, 7, 6, 20, 0]
  - [58, 10, 2.0946573593854176, 2.931930180682518, 0, 5800, 9, 6, 20, 0]
  - [59, 10, 1.6725184076668844, 2.8165156199950854, 0, 5900, 6, 6, 20.01, 0.01]
  - [60, 10, 1.9211276356550484, 2.8691828657665175, 0, 6000, 7, 6, 20, 0]
  - [61, 10, 1.737099653898293, 2.760368030116019, 0, 6100, 8, 6, 20, 0]
  - [62, 10, 1.434445771142008, 2.605533034103745, 0, 6200, 8, 6, 20, 0]
  - [63, 10, 1.9799083099094326, 2.9388322679693557, 0, 6300, 8, 6, 20, 0]
  - [64, 10, 1.851964911327097, 2.8603989950206548, 0, 6400, 8, 6, 20, 0]
  - [65, 10, 1.7908437788551084, 2.756387750424298, 0, 6500, 7, 6, 20.01, 0.01]
  - [66, 10, 2.0242078936344967, 2.899698906024444, 0, 6600, 10, 6, 20, 0]
  - [67, 10, 2.180608014684893, 2.9988535588393836, 0, 6700, 10, 6, 20, 0]
  - [68, 10, 2.332907399857016, 2.8997684861140463, 0, 6800, 10, 6, 20, 0]
  - [69, 10, 2.3870228069658648, 3.0294083714486395, 0, 6900, 8, 6, 20, 0]
  - [70, 10, 1.8598198699611055, 2.8569729589711534, 0, 7000, 8, 6, 20, 0]
  - [71, 10, 2.276986151916296, 3.065745181694386, 0, 7100, 10, 6, 20, 0]
  - [72, 10, 1.8781398002701235, 2.702933587760991, 0, 7200, 6, 6, 20, 0]
  - [73, 10, 1.604861027045913, 2.6636642121450134, 0, 7300, 10, 6, 20, 0]
  - [74, 10, 1.765427271651602, 2.593938235927552, 0, 7400, 10, 6, 20, 0]
  - [75, 10, 2.135967577044655, 3.044659893153954, 0, 7500, 10, 6, 20, 0]
  - [76, 10, 2.5252267492763654, 3.074557315943086, 0, 7600, 8, 6, 20, 0]
  - [77, 10, 2.531177204135947, 3.308177805087508, 0, 7700, 8, 6, 20, 0]
  - [78, 10, 1.9339991124008824, 2.7968098725396757, 0, 7800, 9, 6, 20, 0]
  - [79, 10, 1.9376294284758224, 2.8322031319405836, 0, 7900, 7, 6, 20, 0]
  - [80, 10, 2.009314130038589, 2.7588429431639105, 0, 8000, 8, 6, 20, 0]
  - [81, 10, 1.591963031004324, 2.5946015510538416, 0, 8100, 10, 6, 20, 0]
  - [82, 10, 1.347355260995462, 2.489871952275207, 0, 8200, 14, 6, 20, 0]
  - [83, 10, 2.642873633350618, 3.2285979730541094, 0, 8300, 9, 6, 20, 0]
  - [84, 10, 1.9313975530031144, 2.9455152926056765, 0, 8400, 11, 6, 20, 0]
  - [85, 10, 2.2009966630953572, 3.05762025632105, 0, 8500, 11, 6, 20, 0]
  - [86, 10, 2.1979971257337736, 2.88072804225789, 0, 8600, 9, 6, 20.01, 0.01]
  - [87, 10, 1.5855777834169225, 2.4317242544333446, 0, 8700, 7, 6, 20, 0]
  - [88, 10, 1.8807968609706536, 2.716377142237574, 0, 8800, 8, 6, 20, 0]
  - [89, 10, 2.097797361365472, 2.6537398820740856, 0, 8900, 7, 6, 20, 0]
  - [90, 10, 1.897945484655415, 2.8364740280405414, 0, 9000, 8, 6, 20, 0]
  - [91, 10, 2.1927300012799495, 2.8354927902403695, 0, 9100, 7, 6, 20, 0]
  - [92, 10, 1.6986983829075524, 2.7350655984704018, 0, 9200, 8, 6, 20, 0]
  - [93, 10, 1.8614321762629589, 2.9899428810635045, 0, 9300, 7, 6, 20, 0]
  - [94, 10, 1.8812599918689503, 3.061374771981697, 0, 9400, 8, 6, 20, 0]
  - [95, 10, 2.2489929154335173, 3.1240864751001634, 0, 9500, 9, 6, 20, 0]
  - [96, 10, 2.6916724918254817, 3.40522962417379, 0, 9600, 8, 6, 20, 0]
  - [97, 10, 1.8385033428241178, 3.0025018987016336, 0, 9700, 8, 6, 20, 0]
  - [98, 10, 1.8379846962409467, 3.0883489932847943, 0, 9800, 8, 6, 20, 0]
  - [99, 10, 2.848909987863544, 3.2816159651966847, 0, 9900, 9, 6, 20, 0]
# checksum f18cfe2e23a5b5cb
