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

rng: 13061873753868898276 501135728161601863 13408947630072170987 8642400473563328205 5471409114648014658 15099080821849749590 9629397913455355195 3824405441677239464 13400750584128845264 43260873971198514 10901409527553123104 8272748370500242032 18376145906808086936 1355964903571862858 7524886591267803619 8650239113424578033 12287388829581746958 5686788933738834522 7994813448664972019 14154210106928064901 10458771248063266889 16549936727003215280 3830512166760308976 11722882427513230065 9724802136976232599 2672172384982155837 18120166623638310423 12223251592518544803 15962056534265836651 16842067780968604229 9653699325964898922 9440685731727388681 11849533107615193937 5775096863845386093 16208824115688724023 7604639365730392609 5484212772826782168 4880720871381627148 17448934672126892401 1411545558795045831 14011749052715952618 15799262024307593968 7477475306872444127 4541292685123558998 3183111628333100581 5499167506702541343 3017133814108539698 2534832019653594043 17470511483122121518 228388100441195746 13301393036588806571 1416761560663541750 9123292264278851071 11178038218163519182 5633852925637915328 5396998745352778667 17301138593424691905 13940289061859971787 14380931822403832819 5589938288241620681 15970677635567526677 1460541977722310220 12436887052879298946 3993075956749141148 11671934665169208336 10106339477666319411 8006993539661818426 15606127493934574461 2084611786007243911 3991372258218042140 14341918384897011513 9943581985871748875 12013721119693293736 1807713494277126191 2772344636509734011 11243325519359390273 620994358572193890 4516031561530449161 5134897977561989468 14445738839109706745 16836752173752707884 889096567700490485 9226202861415407986 17498456823471641269 9264081930350412743 9887730220565417716 13062164824593206698 11776130517425500105 3705652159810710185 17772747528314070602 7403380884645518802 16795856508859789725 900372968352656001 2314062202184765725 6979069842129184420 10333543533779086399 10564896283738747162 7168822390517821762 7736978508750541694 4113038156337091388 13459774349004931106 1165719150374782505 857831364490864679 4098809412062033707 12150052223823454749 14891453745555802998 4614207794153539058 6119244178631161120 6601980300468279402 13899301483398539497 1068511730167514568 4253832861784387505 6735289554826864303 8551252783319422240 14548798442366608488 15868828953169909447 15550669980212623793 12942551038256400836 17389641246473951784 10100630500599951347 7827121474404235734 13013696302613415296 13333880393549859131 7101065402202461453 17192140511834608038 13252918877791903347 11919590930424786822 1394901086200784806 922958675147021925 12367470886505468120 5612221221099569121 12401803460471245180 15835064408450218183 14227150083602863058 5401126631942466283 5444920499280766750 10137017018542170940 1666828986888970403 12733474465040324841 8385175534827003836 11971555716814554836 9642881010639045234 6756471273434173436 5625359700998088298 10972008005656579008 17451272230117172683 3630824141379140307 8340937973172006747 14695514620429803498 4711142879837646848 18262539155263682277 6679612507467017241 2922288684302452747 13963161613128834110 4810872207063865532 15455752812856431070 18100487122002368659 9553664759725516596 13634600914184279820 10446947108196718018 8070976249518996594 12568591888865350072 10243101632276627784 12682371368152726247 11001226205854855285 81883906083588548 3770066071116083664 1174929684079172164 5572544151413942489 2101303172541356800 12034468853945813654 8514493504067989635 8014192494516752178 15525467098171272225 17827417453246098336 2453165346197159301 14311031845586497877 10600669483231102984 12288586375207095859 2428613962524707745 18223338657662591598 2599739881799319343 12114492203335419521 11469243141499895478 4508164927940756176 10180324563068934159 2915144100621065848 14322709323546158605 16748784925659213406 5803675806726521641 316076982512732041 10518027554569995610 4420082012310995200 14413408743192434877 786493838941687092 12778353709624119182 13502762429314491153 2060474229568029994 17319352837463561722 10299006606797273699 4684235818091130278 11023108008846665586 11192226231486909018 1198256844704255235 10487687373276363623 7263188697614263937 6360672498801165221 15695934336470664438 15124049402026225594 5343861419687099003 7217084822228016812 16796550229918377673 3248373946702006091 1160544482548777821 2685226089331855354 15076091797001766405 2792971053734604229 12746645380696326505 8126464420094440706 14407527544458372941 15746167960137816971 17631544004601113655 17415501880179300551 13802234542817114632 16328341791324665107 17522545186248884316 15987556050661594208 6320673654754586150 13978830779371292238 1395082735853526486 4955453667294252985 17649420395939873325 10916905034544278733 1034954634170334168 8248132811720776572 16858139855721656889 5153359073511591122 11526351837856439346 10638157837260284234 11482013929800037195 2394159066882101824 15083529385974998180 8236030190287127331 507541366002827262 1641186861669486728 376947501314226413 8771089845711688131 18073694765653253773 17215149666859062510 10732083383706675940 9401425977445852017 3249205729440240005 8541026098437148411 4168562615453641527 17801575459670964048 4701241054098946341 11362141401240748989 14591415640473299857 4559612471682809690 9484179290530833611 3522737922743213884 11759848710837937024 7190501448802982092 4038302026132450758 13024362195684896846 12852473853064200997 6132384723459216082 11842359921359557396 14746910417000049058 4041846618297700472 12018054128028140439 2972088969593633634 2235184706869259628 12680087135547288212 17071377072005920830 17761084027089613071 10514619781776951595 11764081832114430397 3385647464008145781 3310233421666762674 4746586569051073262 14181217568395130227 9237708998470028898 10199537524288460678 16318814133567368138 2582042364330688262 354333005988326371 16116231856325893248 4362624359204279803 17577188566738042978 15022749502305959247 13023492650835105690 9073505750612617019 14969803948343033626 17015435393813384590 8376942061821979257 15435515458943626911 3155353352809416364 42981434866351189 6811031800717384209 9695709906717142553 8919327164543938819 6124439191529934518 10519269601758249026 1642226931371545006 7893990920954982917 15086607910900637062 11441650803832835657 12612960121026900897 8991459659752437876 13697336585571523902 12069110571390211628 303
next_genome_id: 10100
next_species_id: 125
threshold: 6
innovations:
  next_node: 15
  next_innovation: 32
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 11, 24], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 10, 22], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 9, 20], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 12, 26], [3, 13, 28], [3, 14, 30], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [9, 6, 21], [10, 7, 23], [11, 7, 25], [12, 8, 27], [13, 7, 29], [14, 6, 31]]
  splits: [[0, 7, 11], [1, 7, 10], [2, 6, 9], [3, 6, 14], [3, 7, 13], [3, 8, 12]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2439167277053898, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.36897590242799283, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5006794582753114, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.5839795236523035, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9435402432174333, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.31336201403296204, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4832115952260136, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7433339504781633, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9103780092615181, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6170383093878234, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0878506272135844, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6213893699509636, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3086094665875583, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9837129645504485, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.11303061977960871, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3311942103828114, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.013786761703196704, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.823867836144137, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.011318182291019697, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.037171801935506, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9178248092275008, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.27303517040523245, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0233664474909574, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1789898368813945, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9864972537160044, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.18000529746288976, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4832115952260136, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.05401080898721755, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.224376512705357, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6170383093878234, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4055466858149058, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6213893699509636, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3086094665875583, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9837129645504485, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5465631237155298, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.29603976209941496, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.013786761703196704, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.852624059104278, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2963228729393401, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7037983381789856, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.08489630097203499, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.18340746874405267, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0233664474909574, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.5839795236523035, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9864972537160044, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6984587897852849, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4832115952260136, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7175250014670755, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9103780092615181, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.3143674189338275, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0878506272135844, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8111090047547975, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4939931980013748, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9837129645504485, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.11303061977960871, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.027020608138287272, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1260915858236074, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.823867836144137, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.011318182291019697, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7037983381789856, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2439167277053898, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6074431526728253, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0233664474909574, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.7259478112316065, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.238350660578861, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2827941537422805, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4832115952260136, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7433339504781633, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9914154938159212, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1500584430030787, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0878506272135844, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9466455607199082, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3086094665875583, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9837129645504485, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.11303061977960871, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3311942103828114, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.013786761703196704, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.823867836144137, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.011318182291019697, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.037171801935506, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.030246517399599188, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.36897590242799283, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0233664474909574, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.7259478112316065, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9864972537160044, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.45395868661250416, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.931812094896823, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.44715181306203244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9914154938159212, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6170383093878234, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4055466858149058, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6213893699509636, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3086094665875583, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6750113904432635, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7146597941570078, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.598294684796465, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.013786761703196704, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.852624059104278, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.13321904566586512, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5983735352398631, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2439167277053898, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.582869211563446, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5006794582753114, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6936797172379556, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9864972537160044, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.31336201403296204, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4832115952260136, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7168101500617372, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9914154938159212, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6170383093878234, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0878506272135844, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7812817997614848, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3086094665875583, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.158407560566199, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.11303061977960871, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3311942103828114, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.013786761703196704, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.823867836144137, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2963228729393401, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7037983381789856, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3650044363295077, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.36897590242799283, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.47965121813198297, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.5839795236523035, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4468562043608384, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.51601833263908, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1864918846978447, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.44715181306203244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6602703113205393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6170383093878234, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4055466858149058, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6213893699509636, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2976866566606673, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9837129645504485, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.24866916051557142, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.598294684796465, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.14985983580853518, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7894928243179662, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.011318182291019697, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5983735352398631, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2439167277053898, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.36897590242799283, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5006794582753114, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.077249584088735, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9435402432174333, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.31336201403296204, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4832115952260136, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.43843076591778224, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9103780092615181, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6170383093878234, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.34120045059700777, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2657512069527743, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3086094665875583, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9837129645504485, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.11303061977960871, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3311942103828114, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.013786761703196704, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.823867836144137, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.22260784005760004, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7835029092633699, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1565168397192045, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.36897590242799283, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.47965121813198297, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.5839795236523035, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9435402432174333, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.18000529746288976, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6578595302978352, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.44715181306203244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5438702828011635, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6170383093878234, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4055466858149058, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6213893699509636, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3086094665875583, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2491216041666915, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.24866916051557142, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.598294684796465, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.013786761703196704, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.852624059104278, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.011318182291019697, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5983735352398631, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9178248092275008, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.024759932990322475, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6046215455724735, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.7259478112316065, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9864972537160044, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.40600673382603514, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1449568329549047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7433339504781633, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9914154938159212, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6417553264707283, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6761672594474426, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6213893699509636, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3086094665875583, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9837129645504485, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.11303061977960871, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5227514626405239, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4525213296393564, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.823867836144137, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2963228729393401, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5442691257461927, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.08397970113332781, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8114932886850723, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.47965121813198297, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.5839795236523035, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.41875917839476307, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.18000529746288976, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4832115952260136, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8047636387619537, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6602703113205393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6170383093878234, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4055466858149058, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6213893699509636, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3086094665875583, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.21417720589151013, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.24866916051557142, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.018189147746611734, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.013786761703196704, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.852624059104278, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.33892458553681204, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5983735352398631, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1950178570210446, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.011100963775222, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7759832551341034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.521141702129758, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.772199786858069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.3635721041271243, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05811135827432401, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1597288700884216, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7814509728102106, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.00861928376289911, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9614174663986257, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6760499564923714, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7978252335961906, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.08040938079713444, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.254308181345394, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.48559781290458326, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.657329379164195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4734324905688377, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6591090313696719, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2030594740273046, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7731119803182855, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1420870516719288, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7759832551341034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.521141702129758, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.466186730326283, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.3635721041271243, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5470478905970524, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1597288700884216, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1873246780846196, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.00861928376289911, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9614174663986257, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1555257755204481, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9774030581698507, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.06205876833799273, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.254308181345394, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.710506621872627, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.657329379164195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4780593682331373, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.004763072983396288, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4374561576659879, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.988015670730744, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1234396811207745, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7134610506885442, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.521141702129758, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.772199786858069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.3635721041271243, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05811135827432401, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1597288700884216, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1873246780846196, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.00861928376289911, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9614174663986257, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1555257755204481, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2146019146266755, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6763753062258665, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.055367633282926, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.48559781290458326, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.657329379164195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4734324905688377, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6591090313696719, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4374561576659879, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1950178570210446, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6520119144097485, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7759832551341034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.521141702129758, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.772199786858069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.9317611424887446, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05811135827432401, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8527589420762824, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.30706185478828807, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.00861928376289911, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7941037205448018, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6760499564923714, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7978252335961906, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.08040938079713444, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9167440640246323, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.48559781290458326, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.657329379164195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5000294217285016, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1832692806417488, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.20863032994726, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1950178570210446, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.011100963775222, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7759832551341034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0211146084462586, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.772199786858069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.682796218019278, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05811135827432401, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8527589420762824, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.30706185478828807, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.00861928376289911, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7941037205448018, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6760499564923714, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7978252335961906, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.08040938079713444, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6650823165598907, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.48559781290458326, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.657329379164195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.058231938484447306, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6591090313696719, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7779274438985209, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7731119803182855, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.011100963775222, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0246226259124014, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.521141702129758, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.772199786858069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.3635721041271243, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05811135827432401, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.0747382916203936, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7814509728102106, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.00861928376289911, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9614174663986257, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1555257755204481, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9774030581698507, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.08040938079713444, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.254308181345394, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3765462131210193, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9554281083471259, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2805960239245782, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6591090313696719, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4374561576659879, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7731119803182855, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9679703032725309, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7759832551341034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.30598080745995393, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.772199786858069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.5854641559150386, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05811135827432401, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1597288700884216, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.32282751655421127, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.00861928376289911, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9614174663986257, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.24036545742576865, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9774030581698507, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.34170745166008665, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.254308181345394, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.48559781290458326, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.657329379164195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2993120975733468, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3771249428372956, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4374561576659879, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1950178570210446, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.011100963775222, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7759832551341034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.521141702129758, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.772199786858069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.3635721041271243, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3669558720251507, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1597288700884216, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7814509728102106, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.00861928376289911, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9614174663986257, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6760499564923714, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9774030581698507, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.06831898782027829, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.254308181345394, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.48559781290458326, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.657329379164195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4734324905688377, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6591090313696719, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.527389102762721, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2675887042988787, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1541391604016968, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7759832551341034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.17002448129650294, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.772199786858069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.04012475328045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05811135827432401, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9051444442395783, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.30706185478828807, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.00861928376289911, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1302858640289755, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.592311201997484, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7978252335961906, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22853771263026607, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.291862521969557, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9618145589484496, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.657329379164195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8118375551327167, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6591090313696719, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4593053113319279, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1950178570210446, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.011100963775222, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7759832551341034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.521141702129758, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.772199786858069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.9015286190925207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05811135827432401, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1597288700884216, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5870423302871872, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18293536891459658, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9614174663986257, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6760499564923714, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7978252335961906, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.08040938079713444, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9102733820241058, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.48559781290458326, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.657329379164195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5147460349508994, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6591090313696719, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2030594740273046, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.844080645078079, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.011100963775222, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7759832551341034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6129348049366874, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.772199786858069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.682796218019278, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05811135827432401, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.23614947754467797, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7922912606194521, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6614358685210562, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9614174663986257, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6760499564923714, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7978252335961906, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.009579858300369698, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.254308181345394, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.48559781290458326, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3629989725274494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3461275392111831, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.08655816736883126, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4374561576659879, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1950178570210446, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5038565075589074, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7759832551341034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.521141702129758, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07933345467767106, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.682796218019278, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9785374757596639, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8527589420762824, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7591044252957468, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.00861928376289911, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.4467257782347054, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26452522787677063, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6526182899792585, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0257269515145224, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9167440640246323, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.48559781290458326, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.657329379164195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.058231938484447306, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6591090313696719, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4593053113319279, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7731119803182855, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5364644534076293, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7759832551341034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.521141702129758, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.772199786858069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.3635721041271243, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05811135827432401, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1597288700884216, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7814509728102106, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.645712389136367, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.312979338338863, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1555257755204481, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9774030581698507, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.08040938079713444, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.254308181345394, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7277486211195043, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.657329379164195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.601449283357405, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7176633756242958, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4531031451694536, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1950178570210446, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.011100963775222, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7759832551341034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2971599737097982, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.772199786858069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.54263737751159, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05811135827432401, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8527589420762824, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7814509728102106, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.583250048254874, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9614174663986257, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6760499564923714, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7978252335961906, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.08040938079713444, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7698770534826134, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.48559781290458326, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.657329379164195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.058231938484447306, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6591090313696719, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2030594740273046, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7731119803182855, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6634865548330258, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7759832551341034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.521141702129758, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.772199786858069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.570388375622634, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05811135827432401, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1597288700884216, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1873246780846196, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6580876211655888, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9614174663986257, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6760499564923714, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9292271593420076, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.08040938079713444, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.254308181345394, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.48559781290458326, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.657329379164195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4734324905688377, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6591090313696719, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4374561576659879, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.35697897332069783, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5835190047608416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8626418218644183, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7745473954993927, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.31279852177529566, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.094302357126528, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.27408654656201037, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2197298188532713, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.415991344615696, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1221908714956953, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3271146382116943, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2080802530108998, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.019910045069202992, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0104598279098491, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9576543255285423, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6505097694516477, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34073202277867926, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5156945657713564, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2275302863459226, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.702780637970738, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1938805214328163, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5835190047608416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5983693100734807, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26382414340994537, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9499062186090201, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.48779082191749945, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.27408654656201037, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7167661411704898, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.408378681459161, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.373880144042703, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5515040215377842, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9301877175555733, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6894273263817884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1211494730074278, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6619058346815481, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.19947377098405, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09304932902634938, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3564666938742644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8385083217799947, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.702780637970738, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.37942057255551825, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5835190047608416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5983693100734807, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26382414340994537, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6551519700042387, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1648578045469149, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6185137394716429, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2197298188532713, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.408378681459161, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2933996214463179, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8192138896891842, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9301877175555733, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6894273263817884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1211494730074278, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6619058346815481, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.19947377098405, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09304932902634938, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.38611846802834465, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1058682650498992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.49078632968300606, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.49241791916207384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3382954938089482, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.381966516820632, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26382414340994537, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.31279852177529566, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.725095788296447, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.31062531260467363, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1191846887780326, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.695485331215097, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9910251276950357, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8192138896891842, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2080802530108998, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6966819128901922, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0104598279098491, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4778739709848281, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6505097694516477, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0482296599200431, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9993324246421782, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8380006939002468, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.702780637970738, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.49241791916207384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3382954938089482, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.608995437740987, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.25275174305405695, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.31279852177529566, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.971367284577201, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.31062531260467363, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0988064338001173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.479890164864401, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9910251276950357, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8116458885284643, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.17976888812231473, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.40515496381890714, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0104598279098491, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4778739709848281, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6505097694516477, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34073202277867926, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6444467910509355, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0406835975856574, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.702780637970738, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.35697897332069783, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5835190047608416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8626418218644183, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7745473954993927, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19674095481287102, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.094302357126528, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.27408654656201037, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2197298188532713, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.415991344615696, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1221908714956953, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.376342227470408, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9227558059314934, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3362500641631778, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4296380847802146, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9576543255285423, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3276113015160987, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34073202277867926, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5156945657713564, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2275302863459226, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.702780637970738, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.23893878413679182, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3382954938089482, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.46860197923690194, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26382414340994537, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6551519700042387, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.83276228259085, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7171373120345972, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.064788217389587, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.51997453161206, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2933996214463179, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8192138896891842, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6173398898806219, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.40515496381890714, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0104598279098491, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6619058346815481, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.19947377098405, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09304932902634938, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3564666938742644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0406835975856574, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.702780637970738, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.35697897332069783, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3382954938089482, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09965533438678431, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7745473954993927, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.31279852177529566, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.094302357126528, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.27408654656201037, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2197298188532713, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.28399534541315474, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5332316512898141, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3271146382116943, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2080802530108998, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.40515496381890714, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6212579233297082, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.45546043391664526, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8127987511603202, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34073202277867926, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7790303664136005, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0406835975856574, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.702780637970738, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11805208164974262, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4728087446653575, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.381966516820632, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26382414340994537, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.31279852177529566, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.094302357126528, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1189891257291312, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2197298188532713, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.479890164864401, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1190049993125928, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3271146382116943, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7681220531098538, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.40515496381890714, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.34353951169787167, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4778739709848281, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.11512227113084328, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34073202277867926, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7790303664136005, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.14787757881089525, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.702780637970738, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.37942057255551825, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5835190047608416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5983693100734807, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26382414340994537, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2719436413689129, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.004020205702097435, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.27408654656201037, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9105245590353537, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.408378681459161, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2933996214463179, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8192138896891842, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6943069083879758, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6894273263817884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8763425062445257, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6619058346815481, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.19947377098405, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09304932902634938, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3564666938742644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2586540676621889, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.29830861271293796, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.048613891320164304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.352449854808474, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.381966516820632, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26382414340994537, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.31279852177529566, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5735704120115379, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7332018461517829, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.059466484883082, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.408378681459161, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2933996214463179, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8192138896891842, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9301877175555733, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8771507597480773, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1211494730074278, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4778739709848281, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6505097694516477, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34073202277867926, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3564666938742644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0406835975856574, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.702780637970738, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1443416812717977, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5835190047608416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5983693100734807, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26382414340994537, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6551519700042387, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.004020205702097435, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.65192513553642, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2197298188532713, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8584420287355354, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2933996214463179, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8192138896891842, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.03311679911177501, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6894273263817884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.410263286894248, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6619058346815481, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.19947377098405, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09304932902634938, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3564666938742644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1058682650498992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.28868512124691276, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.49241791916207384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3382954938089482, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8626418218644183, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3570216810067532, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.31279852177529566, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5491717345520446, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.31062531260467363, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2197298188532713, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.479890164864401, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9910251276950357, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3271146382116943, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2080802530108998, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.019910045069202992, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0104598279098491, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4778739709848281, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7806943014090126, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4240736555481591, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7790303664136005, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0406835975856574, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.702780637970738, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5578336895011219, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5835190047608416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.11274523332887071, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6489746193827641, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6551519700042387, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.004020205702097435, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.27408654656201037, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2197298188532713, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.494020345850181, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2933996214463179, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8192138896891842, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5033860841708127, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6894273263817884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1211494730074278, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6619058346815481, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.19947377098405, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09304932902634938, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3564666938742644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1058682650498992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.702780637970738, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.752650239704014, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3382954938089482, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.381966516820632, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26382414340994537, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.25031951841960776, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.094302357126528, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.31062531260467363, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.070341627711404, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.479890164864401, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9910251276950357, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3271146382116943, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2080802530108998, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.019910045069202992, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0104598279098491, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9576543255285423, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6505097694516477, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34073202277867926, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7790303664136005, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.36153513702082557, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.702780637970738, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1000743444071905, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5122099677745346, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8238912213879817, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3564598767960097, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1363458527484285, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9602590136583, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3651917731432084, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.007977674347746877, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.212368372352314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2996488492646616, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1445201487774623, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3596848248706572, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3086094665875583, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7938586191817557, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9126751520076726, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.19061682725264373, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4867778065069443, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5397710961075266, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.48572447383183326, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.259582803923495, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1000743444071905, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6947254959792806, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8238912213879817, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3564598767960097, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.301563726731449, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9602590136583, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3651917731432084, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.29690511640379136, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.212368372352314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1573760677732214, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1445201487774623, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3596848248706572, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9453161660824367, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7938586191817557, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9126751520076726, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3923232012649844, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4867778065069443, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8473242954483078, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.006802514995953857, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.197677419226171, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1000743444071905, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5122099677745346, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8238912213879817, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6471178924745207, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6441017496876353, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9602590136583, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.22170602784104165, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10100586816316977, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3123030927129242, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2996488492646616, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6697849621469871, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3596848248706572, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3086094665875583, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8800250987755938, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9126751520076726, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8727243303170912, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.30758666248302957, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5397710961075266, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.48572447383183326, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.8532426408856173, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7905108439843601, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5122099677745346, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8238912213879817, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1924585470236173, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7544325757737709, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7670655132853927, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3651917731432084, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.007977674347746877, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.051063986726615385, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2996488492646616, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.558632751989218, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3596848248706572, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9539867215415452, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9948295147806039, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9126751520076726, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.19061682725264373, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4867778065069443, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5397710961075266, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2576107732051407, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.259582803923495, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1000743444071905, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9692538266906736, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8238912213879817, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3564598767960097, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6441017496876353, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9602590136583, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3651917731432084, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0799346516837558, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3123030927129242, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.141594811805147, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6697849621469871, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3596848248706572, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3086094665875583, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7938586191817557, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0036256694232955, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6948347422261281, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.30758666248302957, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5397710961075266, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.48572447383183326, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.259582803923495, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.21423996608419615, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5122099677745346, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8238912213879817, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3564598767960097, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1363458527484285, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9602590136583, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3651917731432084, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.007977674347746877, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1043045875996595, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2996488492646616, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.14679032479463516, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2656207087231686, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5947680909360464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7938586191817557, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9126751520076726, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.19061682725264373, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4867778065069443, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5397710961075266, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.29155445696311266, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.259582803923495, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1000743444071905, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5122099677745346, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8238912213879817, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6954824650373386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6441017496876353, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9602590136583, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.028882186869559, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.007977674347746877, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.012558947054052028, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2996488492646616, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.415233738270832, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3596848248706572, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3086094665875583, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7938586191817557, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9126751520076726, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.411464831971441, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.30758666248302957, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5397710961075266, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.48572447383183326, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.259582803923495, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1000743444071905, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5122099677745346, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8238912213879817, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3564598767960097, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1363458527484285, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.206904217480946, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3651917731432084, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.007977674347746877, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.212368372352314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2996488492646616, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1445201487774623, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3596848248706572, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3086094665875583, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7938586191817557, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9126751520076726, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7324268350203209, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4867778065069443, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.028718169352449308, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.48572447383183326, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.166890951608943, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.137378041428027, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9136658019339841, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0452890023565935, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3564598767960097, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6441017496876353, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9602590136583, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3651917731432084, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.007977674347746877, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3123030927129242, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2996488492646616, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0700723086464359, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3596848248706572, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.523927703679092, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7938586191817557, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9126751520076726, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8727243303170912, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.30758666248302957, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5397710961075266, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.48572447383183326, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.259582803923495, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1000743444071905, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5122099677745346, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8519821757075599, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3564598767960097, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6739870765550806, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9602590136583, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3651917731432084, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10300287347630353, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.09736749158681765, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2996488492646616, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6697849621469871, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3596848248706572, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3086094665875583, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7938586191817557, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9126751520076726, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8727243303170912, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.30758666248302957, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5397710961075266, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.48572447383183326, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.259582803923495, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1000743444071905, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6123135284059988, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8238912213879817, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3564598767960097, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1363458527484285, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9602590136583, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3651917731432084, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.007977674347746877, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9513548286389555, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9203466850633009, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1445201487774623, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3596848248706572, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9317191675732073, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8315344957062184, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9126751520076726, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.19061682725264373, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4867778065069443, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5397710961075266, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.48572447383183326, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.752675978398311, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5506520110770352, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.816599888800083, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6995142916629495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.029008679939652775, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.772199786858069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.21591932216254925, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0976444109197852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.3708242519361185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.7157240910321625, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3410160417719241, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.0146508436110246, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41385480231322125, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.818823138596045, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.04252424718029879, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5288274032008163, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.746840614762993, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.657329379164195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7258646312955506, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.05795669837851915, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9994928763022344, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5506520110770352, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.816599888800083, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6995142916629495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.029008679939652775, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.772199786858069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.33984749446211715, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1397455747700298, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.3708242519361185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.092284729573324, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7298530405622505, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.0146508436110246, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6557076845346204, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.818823138596045, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6057729721747831, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4791996280833217, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.746840614762993, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.657329379164195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5993174924535468, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.05795669837851915, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9994928763022344, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.6013665931621364, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.816599888800083, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6995142916629495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9292962980434945, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7478914324989918, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.995519222279205, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.33974325826783647, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.3708242519361185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.117064020362821, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4462862151778602, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.347088154845894, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.23735588585323253, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.761246279779483, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.36051370062955224, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6243968424624713, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6762675363823982, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6884897370526687, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7258646312955506, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06982966284643992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2051252621461908, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.106655708128569, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.816599888800083, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6995142916629495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.029008679939652775, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.772199786858069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.46589683961642847, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1411416711015232, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.3708242519361185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.7745144711855945, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6656994366759488, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.0146508436110246, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41385480231322125, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.818823138596045, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.04252424718029879, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5288274032008163, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3337896345900373, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1048937767376934, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7258646312955506, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.04697131263010905, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.558673051558214, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2206575103029094, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5684939284225652, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5551093604117723, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9292962980434945, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7478914324989918, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.995519222279205, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.33974325826783647, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.3708242519361185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.117064020362821, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7975263610092311, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3408604947503002, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5033916999725006, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.761246279779483, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9381622805001613, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1592978349231659, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.5888462051171346, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9048363386487757, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7258646312955506, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06982966284643992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3830529037222503, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5506520110770352, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.816599888800083, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6995142916629495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.12366109735144498, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.772199786858069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.21591932216254925, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0976444109197852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.287643133311624, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.7604502070243435, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3410160417719241, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.0146508436110246, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41385480231322125, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.818823138596045, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.04252424718029879, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1188052476413755, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.746840614762993, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.657329379164195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7258646312955506, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.027664734911748923, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9994928763022344, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5506520110770352, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.816599888800083, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6995142916629495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3935354750389954, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6768206254281959, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.6978248528812965, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0976444109197852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7138230476337095, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.117064020362821, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7975263610092311, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6893904342216113, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41385480231322125, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7193934436162622, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.04252424718029879, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5288274032008163, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.746840614762993, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5118441122889243, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7258646312955506, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8278456338120349, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9994928763022344, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5506520110770352, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.816599888800083, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6995142916629495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24732080151671904, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.772199786858069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.21591932216254925, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0976444109197852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.332353040742019, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.7157240910321625, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8697185865734411, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.0146508436110246, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41385480231322125, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.818823138596045, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.04252424718029879, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5288274032008163, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4708574157642507, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5564843411353855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7258646312955506, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.764172034693017, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9994928763022344, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4478669120081222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.22460426415875467, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6995142916629495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9292962980434945, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8997725877152937, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.063937824358833, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.33974325826783647, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.709857474655747, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.117064020362821, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7975263610092311, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3408604947503002, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.0911687659723529, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.761246279779483, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.36051370062955224, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6263475252255716, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.7361507776989726, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1304207849889435, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7258646312955506, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06982966284643992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9994928763022344, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6086295443801315, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.816599888800083, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6995142916629495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.029008679939652775, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.772199786858069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.21591932216254925, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0976444109197852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.990631307136259, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.458883318376641, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3410160417719241, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.0146508436110246, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41385480231322125, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.818823138596045, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.04252424718029879, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5288274032008163, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3653086208039067, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.657329379164195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7258646312955506, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.05795669837851915, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.1569129397164506, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2482124787801663, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.92665491883125, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5551093604117723, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9292962980434945, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5673722358171491, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.6978248528812965, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6636236270176092, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.6364135179864383, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.731919615556794, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7975263610092311, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7777097639140214, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5033916999725006, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6322487947996105, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.521299402618454, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6263475252255716, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9663762883615155, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5118441122889243, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7258646312955506, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06982966284643992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3830529037222503, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5506520110770352, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.485603911174854, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6995142916629495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9292962980434945, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.772199786858069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.995519222279205, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2480841880886517, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.3708242519361185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.345233414686111, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8137638790151023, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0713977498407365, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41385480231322125, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.818823138596045, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.36051370062955224, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1592978349231659, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.746840614762993, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5126001463817227, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7258646312955506, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.05795669837851915, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9994928763022344, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2482124787801663, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.892184095848607, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5551093604117723, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9292962980434945, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.38119140710670485, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.6978248528812965, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6636236270176092, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7138230476337095, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.117064020362821, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9642186518197848, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3408604947503002, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5033916999725006, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6575228022994785, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6471061103734806, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6263475252255716, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.5888462051171346, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6462668397542148, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7258646312955506, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06982966284643992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3830529037222503, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2482124787801663, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8700869230207928, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5551093604117723, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9292962980434945, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6768206254281959, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.6978248528812965, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5549330620731705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7138230476337095, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.117064020362821, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8137638790151023, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3408604947503002, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5033916999725006, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.818823138596045, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.36051370062955224, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1592978349231659, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.38390722429599, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5118441122889243, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.259972041514961, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06982966284643992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7391529888127126, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5506520110770352, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9073441572571509, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6995142916629495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9292962980434945, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7003957157750973, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.995519222279205, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4869263020275465, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.3708242519361185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.7157240910321625, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.120328432522645, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.0146508436110246, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5033916999725006, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9441689660498759, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.04252424718029879, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1592978349231659, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.746840614762993, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5126001463817227, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.40821988291303835, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06982966284643992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9994928763022344, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.636759593692593, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.053475542968608014, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.01565991007890835, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8527731601678626, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.29711393662111674, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1343678527002403, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6933467677768036, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4157855173492566, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.05440011518388188, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.029087317985746, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04391631824720371, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.612421346696765, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.2058413641703507, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.241029526959017, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5072556308501662, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8207714046911717, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.142844400114474, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8930210845529676, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.027887702023229266, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6422781787599057, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.636759593692593, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.053475542968608014, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.01565991007890835, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8527731601678626, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.29711393662111674, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1343678527002403, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6933467677768036, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.42476386091974333, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6819784171966844, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.820115811113782, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04391631824720371, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.612421346696765, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.2058413641703507, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5265498769817583, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5072556308501662, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9903931745891936, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.142844400114474, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8930210845529676, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.027887702023229266, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6422781787599057, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8393032286776414, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.053475542968608014, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.01565991007890835, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8527731601678626, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11143966198883426, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1343678527002403, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6933467677768036, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.39031718204728977, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.05440011518388188, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1628080083032932, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04391631824720371, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.612421346696765, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.2058413641703507, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.241029526959017, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5072556308501662, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2310124445359756, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.142844400114474, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2359741353598372, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.027887702023229266, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6422781787599057, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.730431204033783, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.053475542968608014, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.01565991007890835, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8527731601678626, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.29711393662111674, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3197112865593286, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6933467677768036, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4157855173492566, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4646774689811523, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8292582516458298, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.05241731834624183, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7678077045043217, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.2058413641703507, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6121650154073183, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1604268941423977, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8207714046911717, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8366437189919633, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9919748288047096, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.027887702023229266, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3161945408056939, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.636759593692593, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.053475542968608014, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.42262814622770495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8527731601678626, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6014088190867719, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1343678527002403, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6933467677768036, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7929250747857449, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.05440011518388188, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.029087317985746, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.39020683888024, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.612421346696765, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.6223736495875696, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.241029526959017, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5072556308501662, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8207714046911717, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.18866859847561246, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8510044236593352, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8386340587878183, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6422781787599057, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.636759593692593, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.053475542968608014, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.01565991007890835, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8527731601678626, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.29711393662111674, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1343678527002403, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7854253737264786, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4157855173492566, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.05440011518388188, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.029087317985746, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04391631824720371, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7678077045043217, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.2058413641703507, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7840377940298595, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5072556308501662, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5127151526732473, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8366437189919633, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9384321860309379, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.027887702023229266, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6422781787599057, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.730431204033783, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.053475542968608014, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.01565991007890835, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8527731601678626, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.29711393662111674, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.630297470956955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2408402991539217, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4157855173492566, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4646774689811523, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8292582516458298, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0575291586253794, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7678077045043217, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.2058413641703507, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.241029526959017, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.26980109392097873, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.906767132666889, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8366437189919633, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.863299724283314, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2598490181178864, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6422781787599057, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.636759593692593, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.108731201228536, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.01565991007890835, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8527731601678626, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.29711393662111674, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1343678527002403, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.10075763141423744, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2411698429524278, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.05440011518388188, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.029087317985746, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04391631824720371, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.612421346696765, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.066330657465099, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9922241805885139, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5072556308501662, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8207714046911717, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.142844400114474, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8930210845529676, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.027887702023229266, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6422781787599057, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9575453432142915, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.053475542968608014, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.01565991007890835, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8527731601678626, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.29711393662111674, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7419916043884642, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9891655155497864, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.41529111955523046, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.031116177518658528, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.029087317985746, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04391631824720371, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.612421346696765, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.2058413641703507, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.241029526959017, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.26980109392097873, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8577611252609153, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8366437189919633, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8930210845529676, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.027887702023229266, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6368800275647925, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1646798078397853, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.053475542968608014, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.01565991007890835, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.20280657362081567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.05310533944773829, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.630297470956955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6933467677768036, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4157855173492566, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.05440011518388188, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.029087317985746, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04391631824720371, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5145977584436624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.2058413641703507, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.241029526959017, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.26980109392097873, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.030941946046832, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.406033203031849, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9346811815808301, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.027887702023229266, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8448188794173842, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5686984068894654, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.053475542968608014, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.01565991007890835, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8527731601678626, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6508027449604357, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0026487966328155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7140333688320308, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4157855173492566, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.05440011518388188, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.029087317985746, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04391631824720371, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.612421346696765, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.2058413641703507, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.241029526959017, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5072556308501662, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8207714046911717, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1504684264674114, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8930210845529676, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.12242014944785443, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6422781787599057, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7395844512698857, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.36897590242799283, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3479995555351567, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.10294422934757441, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.493567798145323, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9563647981964524, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3997172961941198, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19219252781467835, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3921745117221709, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18089153043862816, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6272006674653083, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8992791810067549, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0326091588474446, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.5400633978711395, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10681695253670281, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.46960343096986445, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6506987978797639, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9852185883446426, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.767938475280981, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.8045076669419093, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5682440728025897, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3560166413097346, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3479995555351567, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.41094464400877406, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.493567798145323, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9563647981964524, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3997172961941198, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19219252781467835, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3921745117221709, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18089153043862816, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4152899792193847, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8992791810067549, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2232650719953337, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.5400633978711395, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10681695253670281, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.46960343096986445, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.27073647702896325, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9852185883446426, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.767938475280981, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.8045076669419093, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.638627810578686, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.36897590242799283, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3479995555351567, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.10294422934757441, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.493567798145323, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7568106781762952, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3997172961941198, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.06268273808517838, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3921745117221709, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18089153043862816, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4438105150334843, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8992791810067549, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0326091588474446, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.5400633978711395, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2100045410007606, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.46960343096986445, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6506987978797639, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5593485325622751, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.966905923050642, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.8045076669419093, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0366319038189045, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.36897590242799283, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08660745583718066, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.10294422934757441, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6426188499645966, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7654470333547032, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3997172961941198, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19219252781467835, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3921745117221709, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18089153043862816, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6272006674653083, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9500400806390125, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6746313691429224, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.5400633978711395, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10681695253670281, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.46960343096986445, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6506987978797639, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9852185883446426, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.767938475280981, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.8045076669419093, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0366319038189045, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6178767415353918, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3479995555351567, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5980886642301966, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0581058571693456, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7654470333547032, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3674552744370405, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19219252781467835, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.46985233258265613, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18089153043862816, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3271060576567674, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9500400806390125, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0326091588474446, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.5400633978711395, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.19571107417707126, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5084469645702858, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6506987978797639, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9220135255292017, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.767938475280981, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.0256236420935982, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7395844512698857, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.36897590242799283, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08507544996975919, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.10294422934757441, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.493567798145323, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9563647981964524, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0158399603452701, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19219252781467835, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3921745117221709, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18089153043862816, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.27881183805932036, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8992791810067549, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0326091588474446, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.678766816676845, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.42969379775132865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7923968911699981, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6506987978797639, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9852185883446426, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4133793123252953, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.8045076669419093, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0366319038189045, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.36897590242799283, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3479995555351567, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.10294422934757441, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.493567798145323, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7654470333547032, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4551959640837258, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06678091469051653, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3637101530857775, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24230575708364735, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.23795402872802768, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.768595477413974, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0326091588474446, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.0861599799244437, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.04381718220331768, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.46960343096986445, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3245187374613427, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9852185883446426, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2369254066382276, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.8045076669419093, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0366319038189045, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.36897590242799283, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3479995555351567, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5432103282304717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1766950989460558, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7654470333547032, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4551959640837258, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19219252781467835, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3637101530857775, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18089153043862816, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3271060576567674, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9500400806390125, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8570016510962408, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.5400633978711395, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.24698899866260482, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.46960343096986445, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6508209223560427, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4412865606732178, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.767938475280981, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.5333013373865625, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7395844512698857, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4499149284691639, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3479995555351567, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.10294422934757441, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.493567798145323, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9563647981964524, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3997172961941198, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19219252781467835, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3921745117221709, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18089153043862816, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6272006674653083, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8992791810067549, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0326091588474446, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.6937355805730987, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10681695253670281, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.46960343096986445, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6506987978797639, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9852185883446426, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.767938475280981, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.8045076669419093, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4063973080267962, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.35487148399467894, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3479995555351567, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.10294422934757441, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.493567798145323, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7654470333547032, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4551959640837258, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19219252781467835, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3637101530857775, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18089153043862816, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3271060576567674, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9500400806390125, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0326091588474446, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.5400633978711395, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.05630682996474003, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.46960343096986445, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6506987978797639, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9852185883446426, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.767938475280981, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.8045076669419093, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0366319038189045, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.36897590242799283, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3479995555351567, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.10294422934757441, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.493567798145323, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7654470333547032, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4551959640837258, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19219252781467835, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3637101530857775, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18089153043862816, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3271060576567674, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.297564325054525, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0326091588474446, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.5400633978711395, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5925096405894488, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.46960343096986445, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6506987978797639, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9852185883446426, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.767938475280981, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.8045076669419093, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.17005577753602652, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.36897590242799283, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3479995555351567, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.10294422934757441, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.493567798145323, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9563647981964524, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3997172961941198, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19219252781467835, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3921745117221709, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18089153043862816, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6272006674653083, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.706368866834437, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0326091588474446, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.5400633978711395, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10681695253670281, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.46960343096986445, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6506987978797639, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.194419641805653, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.767938475280981, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.8045076669419093, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4478669120081222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4425591436952923, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6995142916629495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.029008679939652775, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.772199786858069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8116321800180962, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0976444109197852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.88873732720886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.710004947998012, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3410160417719241, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.0146508436110246, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41385480231322125, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.818823138596045, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.04762257194202868, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5288274032008163, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6999425400699955, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.657329379164195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7258646312955506, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06982966284643992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9994928763022344, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4478669120081222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.816599888800083, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6995142916629495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.029008679939652775, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.772199786858069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11701097986454145, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0976444109197852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.3708242519361185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.800124867799773, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.11731667817679226, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7220983956281661, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9948387952476305, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.818823138596045, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.04252424718029879, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5288274032008163, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.565756802765625, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.657329379164195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7258646312955506, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06982966284643992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.631231003601294, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4478669120081222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4425591436952923, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6995142916629495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.029008679939652775, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6250415462576855, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7226472365131043, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5532797528034374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.3668085687983447, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.559599871560738, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.11731667817679226, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.0146508436110246, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5879470053123592, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.818823138596045, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.04762257194202868, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5288274032008163, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.746840614762993, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.657329379164195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7258646312955506, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.12413873751738372, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9994928763022344, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 14, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4478669120081222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.816599888800083, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1783288004795553, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.029008679939652775, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.772199786858069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1559955474285022, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8029665933857464, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.8099822102756145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.899406616171397, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.49561500273557246, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6675752049384043, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6568345959983499, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.818823138596045, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8891106985677295, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7399577606725325, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3702544411135666, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.1154252871260786, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7258646312955506, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.09374479280060637, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.631231003601294, enabled: true}
      - {innovation: 30, source: 3, target: 14, weight: 1, enabled: true}
      - {innovation: 31, source: 14, target: 6, weight: 4.559599871560738, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4478669120081222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.816599888800083, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.786617787878334, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0003888476601174688, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.772199786858069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1559955474285022, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0976444109197852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.3708242519361185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.559599871560738, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.40603971175986486, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9863717108556933, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41385480231322125, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7327797155301397, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6067508760554491, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.935449471152381, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9509501406681347, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8281732244155353, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7666688482248912, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.23622213316575968, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9994928763022344, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4478669120081222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8474380740908188, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6995142916629495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0003888476601174688, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.772199786858069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06657227649988924, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0976444109197852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.3708242519361185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.325795177549941, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3410160417719241, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.5871187853642326, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6042979522255949, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.818823138596045, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6067508760554491, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7119102237637618, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5649452762261227, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.657329379164195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7666688482248912, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06982966284643992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9994928763022344, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4478669120081222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.816599888800083, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7746424186564577, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14074978627651383, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.772199786858069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8116321800180962, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0976444109197852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.3708242519361185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.559599871560738, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3410160417719241, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.0146508436110246, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41385480231322125, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.818823138596045, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.04762257194202868, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5288274032008163, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9509501406681347, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7574740390037527, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7258646312955506, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9820263375097233, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9994928763022344, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4798778030131747, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5309818433236666, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6820841062516132, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1743790017307156, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.772199786858069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1559955474285022, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5532797528034374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.3708242519361185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4271850280917897, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3410160417719241, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.0468320379267966, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41385480231322125, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4901387573807127, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9040215165076364, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.46104267400441334, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.0761697539774158, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9589515755831846, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7258646312955506, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.432506467643448, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3121116978815213, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4478669120081222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.816599888800083, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6995142916629495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0003888476601174688, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1557799400233313, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1559955474285022, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.511621223007488, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.3708242519361185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.559599871560738, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3410160417719241, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.0146508436110246, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41385480231322125, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.40289809552561556, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6067508760554491, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6127529954412152, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9509501406681347, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.657329379164195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.11893516439258167, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9820263375097233, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.8753893815900353, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4478669120081222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.786661837826112, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9640975296809567, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.029008679939652775, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6406452894028094, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11701097986454145, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0976444109197852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.9995687582624093, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.559599871560738, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3410160417719241, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.0146508436110246, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6400998131891644, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2395428066558196, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6754176620190874, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7399577606725325, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.746840614762993, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.296549862493494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7258646312955506, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.02258773549647397, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.631231003601294, enabled: true}
species:
  - id: 1
    best_fitness: 10
    last_improved: 17
    created: 0
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010]
    representative:
      id: 9908
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.125815791954021, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.36897590242799283, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.82099514059207, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.7259478112316065, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.9435402432174333, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.31336201403296204, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.4832115952260136, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.1211029701941397, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.0784997058350108, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.6170383093878234, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.633909203508551, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.2735269588213447, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.3086094665875583, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.412925411041192, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.35833948921655956, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.19283738808735051, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.013786761703196704, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.225285355270481, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.902019481341975, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.1686934438757985, enabled: true}
  - id: 100
    best_fitness: 10
    last_improved: 91
    created: 84
    members: [10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025]
    representative:
      id: 9917
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.1950178570210446, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.011100963775222, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.7759832551341034, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.0640769520294486, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.772199786858069, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 3.3635721041271243, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.1139043736546832, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.42626693646846125, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.4985011069288851, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.00861928376289911, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.9614174663986257, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.6760499564923714, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.7978252335961906, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.08040938079713444, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.6467232833629386, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.48559781290458326, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.7660706959184744, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.4734324905688377, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.165788986870139, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.1106058889738506, enabled: true}
  - id: 103
    best_fitness: 10
    last_improved: 96
    created: 86
    members: [10026, 10028, 10035, 10036]
    representative:
      id: 9971
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.001229286103096472, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.6560823961834525, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.46080173616953624, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.29148816425825747, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.41355793778480154, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.9523730776132778, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.49901407411915755, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.8488050248595855, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 4.992063393151153, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.360312919034576, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.1328909437905978, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.319828520476122, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.019910045069202992, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.1211494730074278, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.8879886841885349, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.6251931577399352, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.09304932902634938, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.1670792477721131, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.0201277586566031, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.748960641089293, enabled: true}
  - id: 104
    best_fitness: 10
    last_improved: 94
    created: 88
    members: [10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051]
    representative:
      id: 9930
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.5234384798132905, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.5122099677745346, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.8238912213879817, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.3564598767960097, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.1363458527484285, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.9602590136583, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.3651917731432084, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.007977674347746877, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.212368372352314, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.2996488492646616, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.1445201487774623, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.3596848248706572, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.3086094665875583, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.991898260334322, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.10205801286153915, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.19061682725264373, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.4867778065069443, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.5397710961075266, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.4796586309392872, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -3.259582803923495, enabled: true}
  - id: 106
    best_fitness: 10
    last_improved: 99
    created: 88
    members: [10054, 10056, 10058, 10060, 10062, 10063, 10064, 10065, 10066, 10094]
    representative:
      id: 9944
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.4478669120081222, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.816599888800083, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.6995142916629495, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.9292962980434945, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.2739146479683328, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 3.9666866445286515, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.33974325826783647, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 3.3708242519361185, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 4.139815989096801, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.852809873573373, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.347088154845894, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.5033916999725006, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.14916132231427004, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.7779150399801649, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.6263475252255716, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -2.0584097318931245, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.5126001463817227, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.3402947100114264, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.06982966284643992, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.9994928763022344, enabled: true}
  - id: 107
    best_fitness: 10
    last_improved: 96
    created: 89
    members: [10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077]
    representative:
      id: 9957
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.83131277631729, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.3657235092999389, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.21933632007995296, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.8527731601678626, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.6576991102810759, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.05748445391185264, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.2605893507721344, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.8262152402436764, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.08265295332783418, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.392520527804095, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.16529623120913853, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.612421346696765, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -3.2058413641703507, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.9395952049208061, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.26571743202404413, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.41833599514156333, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.20170286668229087, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.09028177764211276, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.5070275664668319, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.6422781787599057, enabled: true}
  - id: 112
    best_fitness: 10
    last_improved: 94
    created: 90
    members: [10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089]
    representative:
      id: 9965
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.9077689283429466, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.36897590242799283, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.08175391911251784, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.2680952282030833, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.493567798145323, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.9563647981964524, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.786257445009748, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.007977674347746877, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.3921745117221709, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.5593189920238022, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.6120828382995717, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.8992791810067549, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.0326091588474446, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -3.5400633978711395, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.42854615983300826, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.3298747678636089, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.9880138386234898, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.9400948126472863, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.767938475280981, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.8045076669419093, enabled: true}
  - id: 122
    best_fitness: 9.603913822222607
    last_improved: 98
    created: 98
    members: [10052, 10053, 10055, 10057, 10059, 10061, 10090, 10091, 10092, 10093, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9999
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.4478669120081222, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.069239465920034, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.4457908326481306, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.029008679939652775, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.336381271719037, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.2600732724585156, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.0976444109197852, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 4.015911883881885, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 4.559599871560738, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.6294287244469197, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 2.0146508436110246, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.41385480231322125, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.818823138596045, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.2932675444570772, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.5288274032008163, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.746840614762993, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.657329379164195, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.7258646312955506, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.06982966284643992, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.9994928763022344, enabled: true}
  - id: 123
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10027, 10029, 10030, 10031, 10032, 10033, 10037, 10038, 10039]
    representative:
      id: 10027
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.1938805214328163, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.5835190047608416, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.5983693100734807, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.26382414340994537, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.9499062186090201, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.48779082191749945, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.27408654656201037, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.7167661411704898, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 5.408378681459161, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.373880144042703, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.5515040215377842, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.9301877175555733, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.6894273263817884, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.1211494730074278, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.6619058346815481, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.19947377098405, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.09304932902634938, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.3564666938742644, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.8385083217799947, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.702780637970738, enabled: true}
  - id: 124
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10034, 10040]
    representative:
      id: 10034
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.11805208164974262, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.4728087446653575, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.381966516820632, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.26382414340994537, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.31279852177529566, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.094302357126528, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.1189891257291312, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.2197298188532713, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 6.479890164864401, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.1190049993125928, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.3271146382116943, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.7681220531098538, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.40515496381890714, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.34353951169787167, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.4778739709848281, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.11512227113084328, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.34073202277867926, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.7790303664136005, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.14787757881089525, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.702780637970738, enabled: true}
champion:
  fitness: 10
  generation: 6
  genome:
    id: 654
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4147680901259658, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3447461652999853, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.050482703916132354, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5576389796626096, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08855092017625221, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.053295794806745844, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9096978528514691, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7365700355659278, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.33344074698861687, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1491368291673867, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2346817855838963, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5477357693978975, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5995965872260796, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7721318456917334, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.005324287159445329, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.36339673299688435, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9051008774475311, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.028925777928505425, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5670989357986549, enabled: true}
history:
  - [0, 3.6759455809098096, 0.09126270889223688, 0.444378611801968, 0, 58, 4, 6, 20, 0]
  - [1, 3.6759455809098096, 0.1448347049527564, 0.5829024706985854, 0, 100, 4, 6, 20, 0]
  - [2, 6.777029166345504, 0.37193700892324516, 1.0945085893757374, 0, 204, 4, 6, 20.01, 0.01]
  - [3, 8.375803246125079, 0.950853975163625, 1.9235882330485734, 0, 392, 5, 6, 20, 0]
  - [4, 8.401567323401839, 1.3446477065816194, 2.19175413021715, 0, 467, 4, 6, 20, 0]
  - [5, 9.663333939289489, 2.0624013534376986, 2.751955600000645, 0, 518, 6, 6, 20, 0]
  - [6, 10, 1.6287689126759646, 2.410996111589317, 0, 654, 6, 6, 20, 0]
  - [7, 10, 1.9329775517352532, 2.8250266449360284, 0, 743, 6, 6, 20, 0]
  - [8, 10, 1.8082997729633619, 2.6656431026477483, 0, 850, 4, 6, 20, 0]
  - [9, 10, 2.1870493911776654, 3.01362637152333, 0, 900, 5, 6, 20, 0]
  - [10, 10, 2.263599992912222, 2.771067631890426, 0, 1000, 6, 6, 20, 0]
  - [11, 10, 2.4936334088752456, 3.2592236332641855, 0, 1100, 6, 6, 20, 0]
  - [12, 10, 2.483702773205505, 3.1525143125165056, 0, 1200, 7, 6, 20, 0]
  - [13, 10, 2.481603976180394, 3.1628199084791118, 0, 1300, 8, 6, 20, 0]
  - [14, 10, 1.8094353815453013, 2.8068742864175973, 0, 1400, 8, 6, 20, 0]
  - [15, 10, 2.5407217500916905, 3.3138211292626196, 0, 1500, 9, 6, 20, 0]
  - [16, 10, 3.08636715369424, 3.4367258007796315, 0, 1600, 10, 6, 20.01, 0.01]
  - [17, 10, 3.2718983003891844, 3.515526887819588, 0, 1700, 12, 6, 20, 0]
  - [18, 10, 3.3817222304541747, 3.355426901384607, 0, 1800, 13, 6, 20, 0]
  - [19, 10, 2.949793335370554, 3.3391005920405346, 0, 1900, 13, 6, 20, 0]
  - [20, 10, 2.9450534573187923, 3.4021491206050314, 0, 2006, 14, 6, 20, 0]
  - [21, 10, 2.940928481063241, 3.3052444738843887, 0, 2100, 15, 6, 20, 0]
  - [22, 10, 3.012765830527547, 3.1904662003275455, 0, 2204, 14, 6, 20, 0]
  - [23, 10, 3.13462065123215, 3.3469845819401876, 0, 2300, 13, 6, 20, 0]
  - [24, 10, 3.6878520728126767, 3.7290471432214045, 0, 2406, 11, 6, 20, 0]
  - [25, 10, 3.0126991897173325, 3.3675216419437364, 0, 2500, 10, 6, 20, 0]
  - [26, 10, 2.9362757300530182, 3.455686004927893, 0, 2600, 8, 6, 20, 0]
  - [27, 10, 2.856395245945058, 3.1976234448564673, 0, 2700, 8, 6, 20, 0]
  - [28, 10, 2.978137788343442, 3.528683502052759, 0, 2800, 8, 6, 20, 0]
  - [29, 10, 3.085982267763204, 3.7848097375018113, 0, 2900, 8, 6, 20, 0]
  - [30, 10, 2.5341313381049617, 3.4485493074774496, 0, 3000, 10, 6, 20, 0]
  - [31, 10, 2.5548357367079757, 3.5392056293131655, 0, 3100, 9, 6, 20, 0]
  - [32, 10, 3.107087208309293, 3.606096452038545, 0, 3200, 10, 6, 20, 0]
  - [33, 10, 3.2741634107861173, 3.6174753414206187, 0, 3300, 9, 6, 20, 0]
  - [34, 10, 3.3199236917951804, 3.7485471537018036, 0, 3400, 11, 6, 20, 0]
  - [35, 10, 2.7531085734059273, 3.3184527387787788, 0, 3500, 11, 6, 20, 0]
  - [36, 10, 2.959992002308026, 3.7001853255249286, 0, 3600, 12, 6, 20, 0]
  - [37, 10, 2.7432626347249, 3.586102989565567, 0, 3700, 12, 6, 20, 0]
  - [38, 10, 3.2394877586354545, 3.7084682797492987, 0, 3800, 13, 6, 20, 0]
  - [39, 10, 3.992870986523211, 3.966735641021144, 0, 3900, 11, 6, 20.01, 0.01]
  - [40, 10, 2.991876993359661, 3.581070073829323, 0, 4000, 11, 6, 20, 0]
  - [41, 10, 3.2751489608588695, 3.8243947664671674, 0, 4100, 12, 6, 20, 0]
  - [42, 10, 3.6682027693351302, 3.7124735566235114, 0, 4200, 9, 6, 20, 0]
  - [43, 10, 2.9242074744131603, 3.5629161308671717, 0, 4300, 9, 6, 20, 0]
  - [44, 10, 2.9869637443150343, 3.4250559149350197, 0, 4400, 9, 6, 20, 0]
  - [45, 10, 2.9492492938586947, 3.587090602510581, 0, 4500, 10, 6, 20, 0]
  - [46, 10, 3.3972158747324084, 3.6465253965064175, 0, 4600, 11, 6, 20, 0]
  - [47, 10, 3.9530151176582033, 3.8982482261003817, 0, 4700, 11, 6, 20, 0]
  - [48, 10, 3.428347555365782, 3.9154642157568507, 0, 4800, 12, 6, 20, 0]
  - [49, 10, 3.346837059213334, 3.715317043295843, 0, 4900, 13, 6, 20, 0]
  - [50, 10, 3.352099924710331, 3.5098598444587368, 0, 5000, 10, 6, 20, 0]
  - [51, 10, 3.398611658329983, 3.575125336592851, 0, 5100, 12, 6, 20, 0]
  - [52, 10, 3.3164777057500703, 3.622992356795229, 0, 5200, 12, 6, 20, 0]
  - [53, 10, 2.7613002270078817, 3.4839666343045854, 0, 5300, 14, 6, 20, 0]
  - [54, 10, 3.9057041386591953, 3.7261860278387458, 0, 5400, 13, 6, 20, 0]
  - [55, 10, 3.6434177681492383, 3.850066862339619, 0, 5504, 10, 6, 20, 0]
  - [56, 10, 3.065454985737324, 3.6822143967719287, 0, 5600, 12, 6, 20, 0]
  - [57, 10, 3.0699924441197117, 3.6629845842562565, 0, 5700, 11, 6, 20, 0]
  - [58, 10, 3.1753857183286844, 3.587063382774574, 0, 5800, 12, 6, 20, 0]
  - [59, 10, 2.9972280944435954, 3.5067116265588303, 0, 5900, 11, 6, 20, 0]
  - [60, 10, 3.296869498841316, 3.5712313863848486, 0, 6000, 14, 6, 20, 0]
  - [61, 10, 3.337472936756647, 3.450555956400888, 0, 6100, 10, 6, 20, 0]
  - [62, 10, 3.0073845342908125, 3.497366721085926, 0, 6200, 8, 6, 20, 0]
  - [63, 10, 3.196004738894574, 3.5210173967600507, 0, 6300, 6, 6, 20.01, 0.01]
  - [64, 10, 3.1613262893742853, 3.6035625669366067, 0, 6400, 9, 6, 20, 0]
  - [65, 10, 2.856321799150038, 3.2302366392540547, 0, 6500, 10, 6, 20, 0]
  - [66, 10, 2.661082707093751, 3.5313553229377734, 0, 6600, 8, 6, 20, 0]
  - [67, 10, 3.3763645531934996, 3.5038625571635578, 0, 6700, 10, 6, 20, 0]
  - [68, 10, 3.368583181718788, 3.703709654137, 0, 6809, 9, 6, 20, 0]
  - [69, 10, 3.138368874535964, 3.5355920413460313, 0, 6900, 10, 6, 20, 0]
  - [70, 10, 3.2007333294370013, 3.6215723592782068, 0, 7000, 9, 6, 20, 0]
  - [71, 10, 3.31205733267433, 3.645825150392846, 0, 7100, 8, 6, 20, 0]
  - [72, 10, 3.298002704294577, 3.7841010870122584, 0, 7200, 7, 6, 20, 0]
  - [73, 10, 3.993380328317359, 3.6938184351733243, 0, 7300, 9, 6, 20, 0]
  - [74, 10, 3.4923455569505197, 3.701379461995346, 0, 7400, 9, 6, 20.01, 0.01]
  - [75, 10, 3.244829297679014, 3.7207302449800874, 0, 7500, 12, 6, 20, 0]
  - [76, 10, 3.352533203890406, 3.6910204039349317, 0, 7600, 10, 6, 20, 0]
  - [77, 10, 2.708083751894516, 3.307219189374539, 0, 7700, 8, 6, 20, 0]
  - [78, 10, 3.357369974147626, 3.542109238451957, 0, 7800, 8, 6, 20, 0]
  - [79, 10, 3.0358373068303224, 3.607601909751598, 0, 7900, 9, 6, 20, 0]
  - [80, 10, 2.8811163751063633, 3.539268850099219, 0, 8000, 8, 6, 20, 0]
  - [81, 10, 2.6881825398656702, 3.3239376085083743, 0, 8100, 8, 6, 20, 0]
  - [82, 10, 2.6147789021312438, 3.21172355779211, 0, 8200, 7, 6, 20, 0]
  - [83, 10, 3.070955672252045, 3.3353718428091064, 0, 8300, 6, 6, 20, 0]
  - [84, 10, 2.9229889504195006, 3.505438993722517, 0, 8400, 6, 6, 20, 0]
  - [85, 10, 2.94099523046706, 3.271867237884774, 0, 8500, 8, 6, 20, 0]
  - [86, 10, 2.4304819028031694, 2.9287636697905186, 0, 8600, 9, 6, 20.01, 0.01]
  - [87, 10, 2.1829249817214946, 2.7131696564809755, 0, 8700, 7, 6, 20, 0]
  - [88, 10, 2.4052330136339846, 3.006370797981664, 0, 8800, 9, 6, 20, 0]
  - [89, 10, 2.270574598117868, 2.9029022003929703, 0, 8900, 14, 6, 20, 0]
  - [90, 10, 2.92279011686178, 3.1163549797673227, 0, 9000, 14, 6, 20, 0]
  - [91, 10, 3.318236487570575, 3.3926774355467892, 0, 9100, 14, 6, 20, 0]
  - [92, 10, 2.4431809882047886, 2.76146753188812, 0, 9200, 13, 6, 20, 0]
  - [93, 10, 2.8710514761038137, 3.1580276998615546, 0, 9300, 13, 6, 20, 0]
  - [94, 10, 3.1774788426811678, 3.32919761038391, 0, 9400, 13, 6, 20, 0]
  - [95, 10, 2.528205427815572, 3.1992371695397033, 0, 9500, 10, 6, 20.01, 0.01]
  - [96, 10, 3.200614830946596, 3.4093504093742935, 0, 9600, 10, 6, 20, 0]
  - [97, 10, 3.3167879081729983, 3.4163438755218136, 0, 9700, 9, 6, 20.01, 0.01]
  - [98, 10, 3.193363672370658, 3.33833820696601, 0, 9800, 9, 6, 20, 0]
  - [99, 10, 2.851123262291787, 3.1539094754550376, 0, 9900, 9, 6, 20.01, 0.01]
# checksum fnv1a64 1fe12467f3682a0a
