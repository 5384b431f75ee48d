taugait_checkpoint: 1
generation: 24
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

rng: 16846637070454055222 12202062417295099615 18189728047243824384 15277352735199924447 5556966472356578486 12161374284007088927 18015573164187551007 2775187654647544653 662881262050689013 14930949788284177353 9989739778744215725 6728084197428233305 11733360525442741287 11544181597492416042 11779561879693430724 8567358659459524241 16038398471582872234 17827022071046495719 16085354403122225003 11730735830044734635 5353771476491793636 1999754914729272786 13539105154712624746 13527161602787154868 10548384383427872973 17877008989851639752 4018426940440517241 9902958928047690383 7749443039616456319 15214934823915646069 17692985413979566245 3826170334471592065 17090641806825108831 72140845226104689 3071581343612032339 16157018961743591251 3324154217313781898 5504953221691997885 13762044666965910970 2987457671522258055 8901779230924424081 5175230809818203133 17619874370340676702 15419736418717306796 8905615476924094904 6565931682175056841 2714652729362321459 10834051805155274953 8341748419992617390 15012116089860698644 11214785323119253094 8536254681134502174 2381376871697009246 9459794168905351249 10561995639729833862 4131906285561468270 14851403748432560539 3812516245777969596 13497776802211701124 10077909858037024243 1003823934521884824 11690546973070719455 3878243193338246458 8467637447819614388 9567697567201813898 13152931837322799879 14500275303078287578 15506702025331557193 3311829313803105078 3896464532960644405 13296382393616154278 10656384252291507000 12606805668553664288 1117465856463603796 2990119841883095668 4087289319923927405 132310211179194737 9191487175434271674 16487043860006581411 8250292377484730767 929402465858018706 10074815924249933887 7636490441288773021 8680109152112287982 3796172989392085152 12253514374870079006 17743537888857380180 9063482416986697147 585285288361689017 6769917600877004454 160434811564164223 5438462965413333540 17375043649539771461 12804962355839670256 2434033850972800866 11861216445561880627 10696811166910983441 3953900316393934993 17577997203044376903 17435338218892601118 12617408647838538993 5631368520188339980 2214101451712438609 17593755645388266328 1536852529993686068 246090126219860734 16787068923560549222 3176656011039729500 13280387105577579698 17553443726639396648 16317354142947567797 10763485926621007617 9549382652077538353 12775327899806408141 5764590943485612200 5901562086507768979 303266346184038512 15673771158973371671 12650311421919994066 11711394062444520941 11235608271987285975 15449922115658318210 15425182294135643702 16778635033966437194 16325543942073737632 4836996994128696096 16022354728720944682 5612654919582577139 12771407986078057090 10196714034129017835 4377436688763626495 13895428991351097323 1765462175012465701 663036112110354757 3357140337087737053 2751859040674950211 12179988882286084329 21450325493711633 17401215350552977408 5549730191144587145 17043473878584980393 1281039889094007420 11279838066987989603 1777180058016381312 11432669865594195282 17148716639529461940 1073448968740879778 13831251010561592890 6140181685908520731 6850449214505289947 3256484168306812988 2964479577453122293 4748321209534979630 14116886803348218179 12003777547321552349 16080708045412936342 13809289142447671433 2512137525150216679 16063031870595897085 15542357664223895578 9733312190427456114 1684863053743843526 1795226008839725250 13014128905777851765 5253235229074519474 6913986886957547642 7753815917948259489 10050387761384493943 11285677844730701446 2850356917142696563 5812209270716502783 17844296176393963792 17239098236363411389 10479471561513503558 10480925555948123422 4536121461670957565 14943764138338960013 726489553068263350 15944820089923756357 8009838095121039619 17899469789051693614 1504390329558788556 16284680167672767614 9433036532262802062 11690265056641785832 247952644348134748 14378765199531561110 10736602244769961453 1760891148138879016 2995207071802572405 1079445193539088578 11292221500556154066 3873964992783904902 298783041339041903 14304355425891105629 15359893904981500181 17062191285393764409 1736061984714541792 12002040101494742905 17733313564962565000 11503439819395823219 3706213412861040314 15534552521773016116 7665092073797146061 10141457413488668437 3937291650595884800 16835126141818123023 6259970608093096633 7019623088389023943 10783721045383121641 12668771800934745931 17393322495921159764 9134877521211840918 10096031556513382664 582795314100653833 8010902367810646189 10092263548690391682 2317621929766016370 4479861874250678761 14325697006046050977 18107238948803355110 13333123026497617858 17132447910673940969 3472710671029584547 5553335345053213419 3010705924838818627 15272221110562331378 917699176056104579 665857297779714638 13239698599396074294 11841678794604621123 12644813617263457631 6751895762721918834 429485970637767086 16871337536885561854 9079113948421943797 5970514107994920206 1014888500587915599 12711208845870881722 15438111607292459195 2396537128333980835 8098777260053971882 7177787769930606869 12430259597562977481 15311842532696541363 13365001136121346731 5236724898318454350 5213074390485574269 7557953282080586015 2515826443953159603 16203475644981018570 5965814203340862147 1262109986012771595 8906335207955580893 486698908028786749 16364786433433285990 3841752257089749854 12884084161734909341 16549191408016725720 9614827755344407683 13017192767573729804 8863127233310498313 11675014084733805426 17434055727333653606 1618307039514691916 12765003810219385272 9018457015986771014 521051102840329664 9753019565174574220 11379692177043523118 8950345818902560431 12537031700051448439 15859806380102128429 4198894266287601870 15747296549153932865 15671364093493210978 8537219197317552694 676784169536915902 11046681764840726259 6717770874209169268 12567622120311147010 17266501499182390924 3486111629690484253 3527540288189833702 3230486974975441892 14882666085545851190 15437241892902294238 17278186649299980628 14435712945957615640 1132562108133068196 6839548127913626794 15043168815281591773 17062281818858122762 12540549770832879849 10721511071277129135 13080260235829621047 646025907108226967 11011319974491629275 16086867246379621122 16154106431993944501 17470365319559882680 10084677413708607424 1291517953170347404 17026883651197049121 8362752053159347698 8003715684111727086 16920111286197502354 7438386654598082561 2774389990815627909 7699465922092427073 13743201333152181735 11662040686545410573 162
next_genome_id: 2500
next_species_id: 3
threshold: 6
innovations:
  next_node: 8
  next_innovation: 12
  connections: [[0, 5, 0], [0, 6, 5], [1, 5, 1], [1, 6, 6], [1, 7, 10], [2, 5, 2], [2, 6, 7], [3, 5, 3], [3, 6, 8], [4, 5, 4], [4, 6, 9], [7, 6, 11]]
  splits: [[1, 6, 7]]
genomes:
  - id: 2400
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
  - id: 2401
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
      - {innovation: 0, source: 0, target: 5, weight: -0.5141239863591682, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.36966237618286657, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5400599861718105, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2198874594442397, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.809203526046903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7878349453208338, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5129667500608388, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.15838823466578, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5782502465569872, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.00967111145718158, enabled: true}
  - id: 2402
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
      - {innovation: 0, source: 0, target: 5, weight: -0.8683548836943364, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1502063387051558, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.991347688719113, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0867205688949246, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.6017479848736373, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2017062353586034, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5129667500608388, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.09808959091996017, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5782502465569872, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1408339604574532, enabled: true}
  - id: 2403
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
      - {innovation: 1, source: 1, target: 5, weight: 0.36966237618286657, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.991347688719113, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.21487131937460813, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9067553891267683, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.291429009721448, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3984698052076291, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.09808959091996017, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5782502465569872, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1408339604574532, enabled: true}
  - id: 2404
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
      - {innovation: 1, source: 1, target: 5, weight: 0.11926195782089333, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6807966574976357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.31770567697547303, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.848225181076211, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.863716072875239, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3450924461918539, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 2405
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
      - {innovation: 1, source: 1, target: 5, weight: 0.11926195782089333, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.755931868949987, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2815091149999105, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4310732276954, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.942260172015055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3450924461918539, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6393882952108619, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.00967111145718158, enabled: true}
  - id: 2406
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3580911943844195, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9923550522002809, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.31770567697547303, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.584487455808053, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.286764881296826, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8487692618279379, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7773063041177508, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6228355528734446, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 2407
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
      - {innovation: 0, source: 0, target: 5, weight: -1.7156644224883002, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.654327567921152, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9414928924200429, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.3622080392063, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0014197542485075, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.0221596965880053, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3984698052076291, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.942582394970641, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.028154614230125507, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.35226183246533627, enabled: true}
  - id: 2408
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
      - {innovation: 3, source: 3, target: 5, weight: -0.9017643975536849, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.947737988423674, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.782146064724074, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5372112544634622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5995959091311925, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.030121595843014076, enabled: true}
  - id: 2409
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
      - {innovation: 0, source: 0, target: 5, weight: -0.8325342505032947, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1502063387051558, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7571466524352477, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8371082586194188, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.6017479848736373, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.1068989048907367, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3984698052076291, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.942582394970641, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4921078819240574, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.04229377137097834, enabled: true}
  - id: 2410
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
      - {innovation: 7, source: 2, target: 6, weight: -0.5919294348936044, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3528051690472344, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.00967111145718158, enabled: true}
  - id: 2411
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.249491320518304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5923815816977248, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5146605075812425, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3908340490830496, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.584487455808053, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.286764881296826, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4366779532969696, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19472096843391576, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14463603366859368, enabled: true}
  - id: 2412
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.36966237618286657, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6807966574976357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2198874594442397, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0148156355134272, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5808954957368355, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6997589500222601, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4370055433119283, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3528051690472344, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.00967111145718158, enabled: true}
  - id: 2413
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
      - {innovation: 4, source: 4, target: 5, weight: 0.9067553891267683, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.291429009721448, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.029067012681538384, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3800283314701889, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6417826115144579, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.38458545779452036, enabled: true}
  - id: 2414
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.249491320518304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5923815816977248, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.017653344921416236, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2068657127817808, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.809203526046903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.837642008295843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4744946301121027, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.37978574115004426, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0190020644393885, enabled: true}
  - id: 2415
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8325342505032947, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1502063387051558, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5333433305669872, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8371082586194188, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6436123111466578, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.4458743784415042, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3984698052076291, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.942582394970641, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.09433329487225497, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14463603366859368, enabled: true}
  - id: 2416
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
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.05191612572467619, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6807966574976357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6710765748759625, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.848225181076211, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.605956268175575, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6580589235497015, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5372112544634622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.030121595843014076, enabled: true}
  - id: 2417
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.42132076257806694, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2931618585941858, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.712741912586247, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6394589473893021, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.757154592271755, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3572562095589966, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7206106070618363, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.09433329487225497, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14463603366859368, enabled: true}
  - id: 2418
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
      - {innovation: 0, source: 0, target: 5, weight: 0.09969344223683996, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11926195782089333, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6807966574976357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5819196684551022, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.6432657869057867, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9629182336317557, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.13233362299469206, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5354656215653855, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.005387418618781448, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15134120728004835, enabled: true}
  - id: 2419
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
      - {innovation: 0, source: 0, target: 5, weight: -2.249491320518304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9255896290844499, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9860504157573097, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5204795298486127, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1199985836773108, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8388030958438244, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.14581164363910593, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4744946301121027, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.34766605232960995, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.340833629328142, enabled: true}
  - id: 2420
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8683548836943364, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1502063387051558, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9300032715879432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2198874594442397, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5192087397451726, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.942260172015055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.13233362299469206, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3450924461918539, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.25601820967923666, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15134120728004835, enabled: true}
  - id: 2421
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
      - {innovation: 0, source: 0, target: 5, weight: -1.189723273562475, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3947271008394437, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9300032715879432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2198874594442397, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6194570320689428, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.0221596965880053, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.22324812299774766, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.294589019880904, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.028154614230125507, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1388936701029803, enabled: true}
  - id: 2422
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
      - {innovation: 0, source: 0, target: 5, weight: -2.249491320518304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11926195782089333, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.053826308114567, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5204795298486127, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.809203526046903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5808954957368355, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3251982651725274, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.982907029309799, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.10852261823205878, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.340833629328142, enabled: true}
  - id: 2423
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2146667917707754, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4384375780594083, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3140926164710388, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4310732276954, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7345423570669443, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9757826372885906, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7236490162862002, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14463603366859368, enabled: true}
  - id: 2424
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3674656481240679, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.99045884154322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.037236771221673126, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9067553891267683, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.291429009721448, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7752126884388622, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.04886772343590762, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8866473104253427, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6883355811340846, enabled: true}
  - id: 2425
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
      - {innovation: 0, source: 0, target: 5, weight: -2.249491320518304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11079958001782607, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5333433305669872, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7494763534823468, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6394589473893021, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.942260172015055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1529173266585686, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.365780103119719, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.34766605232960995, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.22316323589656134, enabled: true}
  - id: 2426
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7241199335679923, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15758033012459563, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.991347688719113, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7249404653141333, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.809203526046903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.942260172015055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3984698052076291, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.09808959091996017, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08201086553989442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1408339604574532, enabled: true}
  - id: 2427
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
      - {innovation: 0, source: 0, target: 5, weight: -0.2277938569464112, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.40016734697074, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5490044299874075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14496033971611366, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.809203526046903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.012856599308696, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07390801615312681, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1570474143540572, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5782502465569872, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.38458545779452036, enabled: true}
  - id: 2428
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
      - {innovation: 2, source: 2, target: 5, weight: -0.8163186323868351, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9995319667014048, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.584487455808053, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.9761425744087813, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2752157495110725, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4928915323909364, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3528051690472344, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.00967111145718158, enabled: true}
  - id: 2429
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8325342505032947, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5060719540444637, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9300032715879432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11539125494753322, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6436123111466578, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0328118469032064, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3984698052076291, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.942582394970641, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7994558909802343, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14463603366859368, enabled: true}
  - id: 2430
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5122030575989123, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.31788495655413673, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7580292765115675, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.17577835378904022, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.584487455808053, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.6013820192252615, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.052176003933365966, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.173269528954018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.005387418618781448, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.037784173614497096, enabled: true}
  - id: 2431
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
  - id: 2432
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
      - {innovation: 1, source: 1, target: 5, weight: -0.5364366944565273, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.991347688719113, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.31770567697547303, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.584487455808053, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.41301714643675, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5129667500608388, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11175580918184516, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8415787835356052, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 2433
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5884779573328487, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3947271008394437, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7777283735205802, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7970437067674256, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.848225181076211, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.863716072875239, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.374837713265216, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.294589019880904, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 2434
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.249491320518304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9811158375930689, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6807966574976357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5375340032481914, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.809203526046903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.942260172015055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4744946301121027, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.25601820967923666, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28228083318554187, enabled: true}
  - id: 2435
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
      - {innovation: 4, source: 4, target: 5, weight: 2.6194570320689428, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.0221596965880053, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.749915808595946, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4744946301121027, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.41867405203226654, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14463603366859368, enabled: true}
  - id: 2436
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5141239863591682, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.36966237618286657, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6926419646876898, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2198874594442397, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.584487455808053, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7878349453208338, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5129667500608388, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8632634998401314, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5782502465569872, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1408339604574532, enabled: true}
  - id: 2437
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7496036531699772, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.33442924364428517, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.991347688719113, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2198874594442397, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.457065329352322, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3262251675660366, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.46891073071811307, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9757826372885906, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14813135574113773, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1408339604574532, enabled: true}
  - id: 2438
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
      - {innovation: 0, source: 0, target: 5, weight: -2.249491320518304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1502063387051558, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.12251640265755448, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4806713101216051, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6194570320689428, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0328118469032064, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3984698052076291, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.942582394970641, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.028154614230125507, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14463603366859368, enabled: true}
  - id: 2439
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
      - {innovation: 0, source: 0, target: 5, weight: -2.249491320518304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.18509294198050558, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6807966574976357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2068657127817808, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.574852335645768, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.757154592271755, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9757826372885906, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7023076706072131, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6135970953620435, enabled: true}
  - id: 2440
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
      - {innovation: 0, source: 0, target: 5, weight: -0.952879495318545, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.05191612572467619, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0209766229782047, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2198874594442397, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.22887446481506, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8996120051927858, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.54211413483437, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.433026695236424, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8000499836639838, enabled: true}
  - id: 2441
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
      - {innovation: 0, source: 0, target: 5, weight: -2.249491320518304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5923815816977248, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6807966574976357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2068657127817808, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.809203526046903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.837642008295843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4744946301121027, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1785425673260224, enabled: true}
  - id: 2442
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
  - id: 2443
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
      - {innovation: 1, source: 1, target: 5, weight: 0.11926195782089333, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9300032715879432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.12974073577826095, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.700955405708747, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.942260172015055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3984698052076291, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5919294348936044, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3528051690472344, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.00967111145718158, enabled: true}
  - id: 2444
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8683548836943364, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2038062819516197, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9300032715879432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2382237546556245, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3860009702132463, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.232355272329852, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3984698052076291, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0710679740115727, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5782502465569872, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6818764778068953, enabled: true}
  - id: 2445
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
      - {innovation: 0, source: 0, target: 5, weight: -3.385653873871906, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.05191612572467619, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5333433305669872, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.712741912586247, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.40015546019262216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.942260172015055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1529173266585686, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.365780103119719, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.09433329487225497, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14463603366859368, enabled: true}
  - id: 2446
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
      - {innovation: 3, source: 3, target: 5, weight: 0.31770567697547303, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.554985437383047, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3511263458332414, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4744946301121027, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 2447
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.08792278321610625, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9860504157573097, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5204795298486127, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9067553891267683, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.782146064724074, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.030212357440971116, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9928505167024871, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2686968934282183, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.340833629328142, enabled: true}
  - id: 2448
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
      - {innovation: 0, source: 0, target: 5, weight: 0.5122030575989123, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.75539670134957, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6807966574976357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8449496667925235, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.6432657869057867, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.352961997801647, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3984698052076291, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6448824867323528, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.005387418618781448, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2207606594340104, enabled: true}
  - id: 2449
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.249491320518304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4751913397075267, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.03692759663845657, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2815091149999105, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.885195692533721, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.0726630210861288, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3295765310470057, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3528051690472344, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7180897292443919, enabled: true}
  - id: 2450
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0678420203291419, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3580911943844195, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9997421744981712, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5586990016723483, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.584487455808053, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7793986677346973, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5592153158807296, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0441047918419812, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8415787835356052, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 2451
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.25812601714592, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.05191612572467619, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.17231972126714268, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.712741912586247, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6394589473893021, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.942260172015055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.531162245769372, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.365780103119719, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3709873824643606, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14463603366859368, enabled: true}
  - id: 2452
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.05191612572467619, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9923550522002809, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3908340490830496, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9067553891267683, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.286764881296826, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.052176003933365966, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4502534383572603, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6417826115144579, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 2453
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11926195782089333, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2327539610896672, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2068657127817808, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9067553891267683, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5808954957368355, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.173269528954018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.005387418618781448, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7971061407342539, enabled: true}
  - id: 2454
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2708296455091704, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8428081963367219, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.712741912586247, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.809203526046903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5808954957368355, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.365780103119719, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.09433329487225497, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14463603366859368, enabled: true}
  - id: 2455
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
      - {innovation: 4, source: 4, target: 5, weight: 1.6981680926284213, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7793986677346973, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4043831302546321, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.030121595843014076, enabled: true}
  - id: 2456
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.18509294198050558, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6807966574976357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2460444407544171, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4310732276954, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.757154592271755, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6012484404800591, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14813135574113773, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.16454936126384695, enabled: true}
  - id: 2457
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2326842653883162, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3947271008394437, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2912582707288478, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6340250534697058, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7521125031221247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8996120051927858, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.13233362299469206, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.294589019880904, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0467258027257424, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15134120728004835, enabled: true}
  - id: 2458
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
      - {innovation: 0, source: 0, target: 5, weight: -0.8683548836943364, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5951933595988066, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9300032715879432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4407182066333959, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.6017479848736373, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.2916056947373455, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3984698052076291, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.19338628370257194, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.25601820967923666, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12176290984510785, enabled: true}
  - id: 2459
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
      - {innovation: 0, source: 0, target: 5, weight: -1.1298656111929486, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.05191612572467619, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4384375780594083, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7122817703908336, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7484918106984266, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.837642008295843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4744946301121027, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5995959091311925, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0030325455967648, enabled: true}
  - id: 2460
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
      - {innovation: 0, source: 0, target: 5, weight: -1.446990779801692, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.05191612572467619, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9285657735057841, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7427723567712374, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8477676466105205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5808954957368355, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3251982651725274, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.982907029309799, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8413142207225817, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 2461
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
      - {innovation: 0, source: 0, target: 5, weight: -1.6776110789554695, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2059684238801915, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.083140573339067, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7122817703908336, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9067553891267683, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7793986677346973, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3984698052076291, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0855583704674416, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.38458545779452036, enabled: true}
  - id: 2462
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.05191612572467619, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.518430608468428, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5204795298486127, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9538838419608813, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.782146064724074, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5372112544634622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5995959091311925, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.340833629328142, enabled: true}
  - id: 2463
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8683548836943364, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11926195782089333, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7011360600725256, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2815091149999105, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.6017479848736373, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.1753836130876394, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1000171028798418, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3450924461918539, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3528051690472344, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.00967111145718158, enabled: true}
  - id: 2464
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
      - {innovation: 2, source: 2, target: 5, weight: -1.2912582707288478, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2084791329902052, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3860009702132463, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3526671174704967, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.17171681640171158, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.294589019880904, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5782502465569872, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.21726785766509482, enabled: true}
  - id: 2465
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.05191612572467619, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6807966574976357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2815091149999105, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3496978637331183, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.037113354244143, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.052176003933365966, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5919294348936044, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.10733902715818347, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.00967111145718158, enabled: true}
  - id: 2466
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
      - {innovation: 0, source: 0, target: 5, weight: -2.7593264292059922, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.654327567921152, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6807966574976357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4806713101216051, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.848225181076211, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.863716072875239, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1026506759606272, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3450924461918539, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 2467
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
      - {innovation: 1, source: 1, target: 5, weight: 0.05191612572467619, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4384375780594083, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7122817703908336, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0023588737164246, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.782146064724074, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6155984174613391, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04316683156092849, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.030121595843014076, enabled: true}
  - id: 2468
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11926195782089333, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.027014976543543234, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2068657127817808, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.809203526046903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5808954957368355, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.173269528954018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.15861457961504777, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 2469
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8683548836943364, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1502063387051558, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9300032715879432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2382237546556245, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.6017479848736373, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.942260172015055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3984698052076291, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3450924461918539, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.560939858390151, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.32083404204125326, enabled: true}
  - id: 2470
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11926195782089333, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6841289635962133, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0856908497308362, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4803457853897062, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5808954957368355, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.173269528954018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.11555401823834799, enabled: true}
  - id: 2471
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
      - {innovation: 0, source: 0, target: 5, weight: 0.8160314494422569, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11926195782089333, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6807966574976357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8449496667925235, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.6432657869057867, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7793986677346973, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3984698052076291, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4043831302546321, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4219321723574268, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.030121595843014076, enabled: true}
  - id: 2472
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
      - {innovation: 2, source: 2, target: 5, weight: -1.2327539610896672, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7122817703908336, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.39442393625387195, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.782146064724074, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.27249721105703845, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5372112544634622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.005387418618781448, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.38458545779452036, enabled: true}
  - id: 2473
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
      - {innovation: 0, source: 0, target: 5, weight: -2.249491320518304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1502063387051558, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6807966574976357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2068657127817808, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.809203526046903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5459902438116435, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0736940966855068, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4744946301121027, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.18800796756254168, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0030325455967648, enabled: true}
  - id: 2474
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.25812601714592, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.05191612572467619, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5333433305669872, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.712741912586247, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.16532425157491215, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.942260172015055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1529173266585686, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.365780103119719, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.09433329487225497, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14463603366859368, enabled: true}
  - id: 2475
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
      - {innovation: 0, source: 0, target: 5, weight: -1.5884779573328487, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.40016734697074, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.243255528044446, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14009519118668473, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9067553891267683, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5529046359801786, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3984698052076291, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3450924461918539, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.04144196862546534, enabled: true}
  - id: 2476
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
      - {innovation: 0, source: 0, target: 5, weight: -1.0998617078389008, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11926195782089333, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6807966574976357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2068657127817808, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.14688628442674623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5808954957368355, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.173269528954018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 2477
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
      - {innovation: 0, source: 0, target: 5, weight: -1.5499530291110986, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1502063387051558, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3787849354843127, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2382237546556245, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.848225181076211, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.942260172015055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3450924461918539, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0155237173464076, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.32083404204125326, enabled: true}
  - id: 2478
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
      - {innovation: 2, source: 2, target: 5, weight: -1.3862355124826158, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2460444407544171, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.6432657869057867, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.352961997801647, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9757826372885906, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14813135574113773, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2207606594340104, enabled: true}
  - id: 2479
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.05191612572467619, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8541534650592155, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7122817703908336, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6981680926284213, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.8381252157025525, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4043831302546321, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.030121595843014076, enabled: true}
  - id: 2480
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
      - {innovation: 1, source: 1, target: 5, weight: 1.40016734697074, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5490044299874075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14496033971611366, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8647233800234366, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7550477186222286, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3984698052076291, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3764285360212871, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6417826115144579, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.38458545779452036, enabled: true}
  - id: 2481
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11926195782089333, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.23112983020311428, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2068657127817808, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.809203526046903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.757154592271755, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.19715272953805985, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0207904076765884, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14463603366859368, enabled: true}
  - id: 2482
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.511975855716452, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6807966574976357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2460444407544171, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4310732276954, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.690957167596154, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9020041326803742, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.609201203161182, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.34380710989201435, enabled: true}
  - id: 2483
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5884779573328487, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3580911943844195, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4850953567087453, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1532282493761815, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.584487455808053, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.286764881296826, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2752157495110725, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6116261040408197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 2484
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.249491320518304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.249427748585473, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7557744446256176, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4335344667678287, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9067553891267683, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.863716072875239, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3450924461918539, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.02992266440247371, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.340833629328142, enabled: true}
  - id: 2485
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
      - {innovation: 0, source: 0, target: 5, weight: -2.249491320518304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9255896290844499, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5490044299874075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.12449450548221819, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9496530911807224, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18640887425865227, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3251982651725274, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.982907029309799, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6417826115144579, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4278646419452723, enabled: true}
  - id: 2486
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.0494074951486459, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7484439127541944, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.31770567697547303, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.584487455808053, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.286764881296826, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2752157495110725, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6116261040408197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.380661152730475, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 2487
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
      - {innovation: 1, source: 1, target: 5, weight: 1.40016734697074, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5490044299874075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14496033971611366, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9067553891267683, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.291429009721448, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3984698052076291, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5723810642568192, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7053969673871778, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.34775498755201095, enabled: true}
  - id: 2488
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
      - {innovation: 0, source: 0, target: 5, weight: -0.2326842653883162, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1502063387051558, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9300032715879432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2198874594442397, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3860009702132463, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.942260172015055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.724951484732907, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3450924461918539, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.25601820967923666, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.32083404204125326, enabled: true}
  - id: 2489
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.249491320518304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.47956545560935876, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9300032715879432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4500540146820065, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3947911916388098, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.0221596965880053, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5931270629276355, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.43533865470171906, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.03578293075116934, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.03971359964326035, enabled: true}
  - id: 2490
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.249491320518304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.49481562334385615, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.01249277255924719, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.53083866577989, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9570406039383261, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.757154592271755, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4744946301121027, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.34766605232960995, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7581936634326316, enabled: true}
  - id: 2491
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
      - {innovation: 1, source: 1, target: 5, weight: 0.05191612572467619, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9923550522002809, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3908340490830496, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.584487455808053, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.3195879594700437, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1110541722310823, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.173269528954018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4505220643456059, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8099276468875989, enabled: true}
  - id: 2492
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.452991055668391, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6659682082614121, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6807966574976357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5204795298486127, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9144839591579785, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.757154592271755, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.173269528954018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.979902050549134, enabled: true}
  - id: 2493
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5122030575989123, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11926195782089333, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6807966574976357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.05994574187200585, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.831506011345073, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.370611980799941, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3984698052076291, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0643891922895694, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.005387418618781448, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2207606594340104, enabled: true}
  - id: 2494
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
      - {innovation: 2, source: 2, target: 5, weight: -1.2327539610896672, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8842168035825072, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.848225181076211, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.863716072875239, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3984698052076291, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3800283314701889, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.005387418618781448, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.38458545779452036, enabled: true}
  - id: 2495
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
      - {innovation: 1, source: 1, target: 5, weight: 0.11926195782089333, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9923550522002809, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.31770567697547303, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.3811228056979523, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.286764881296826, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3786111146007065, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6116261040408197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8415787835356052, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14191765072271084, enabled: true}
  - id: 2496
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8325342505032947, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3947271008394437, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2912582707288478, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9335955178491386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8581402958779105, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8996120051927858, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3984698052076291, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.294589019880904, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7994558909802343, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14463603366859368, enabled: true}
  - id: 2497
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9677413918058384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.18509294198050558, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2180725091098421, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2068657127817808, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4310732276954, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.4217962952173484, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9757826372885906, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14813135574113773, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14463603366859368, enabled: true}
  - id: 2498
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8527400193886916, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2711593314450091, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9352120502153471, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6436123111466578, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0328118469032064, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.942582394970641, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2538849712286964, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4152154343992575, enabled: true}
  - id: 2499
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5884779573328487, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11926195782089333, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9300032715879432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8371082586194188, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.848225181076211, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0328118469032064, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3984698052076291, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3450924461918539, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14463603366859368, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 13
    created: 0
    members: [2400, 2401, 2402, 2403, 2404, 2405, 2406, 2407, 2408, 2409, 2410, 2411, 2412, 2413, 2414, 2415, 2416, 2417, 2418, 2419, 2420, 2421, 2422, 2423, 2424, 2425, 2426, 2427, 2428, 2429, 2430, 2431, 2432, 2433, 2434, 2435, 2436, 2437, 2438, 2439, 2440, 2441, 2442, 2443, 2444, 2445, 2446, 2447, 2448, 2449, 2450, 2451, 2452, 2453, 2454, 2455, 2456, 2457, 2458, 2459, 2460, 2461, 2462, 2463, 2464, 2465, 2466, 2467, 2468, 2469, 2470, 2471, 2472, 2473, 2474, 2475, 2476, 2477, 2478, 2479, 2480, 2481, 2482, 2483, 2484, 2485, 2486, 2487, 2488, 2489, 2490, 2491, 2492, 2493, 2494, 2495, 2496, 2497, 2498, 2499]
    representative:
      id: 2308
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.503421835827344, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.13320048898227338, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.0259911426597, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.3908340490830496, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.938989760023177, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -3.286764881296826, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.370222878444505, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.8632634998401314, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.8415787835356052, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.0033019217598118, enabled: true}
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
# checksum fnv1a64 b7ada7fdfafd2a11
