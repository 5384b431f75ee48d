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

rng: 11280338691124396562 3374485618379879408 3419851484842906140 18335837050540642231 12345272029232218451 4299461424723500326 3047191029034546481 8034704374439705898 11559233721154532161 11649334790730604567 3871908156471989758 7100984551789335855 9393064989647532374 2006983055083034042 6187537679881614651 1906693584388372767 4554548718306882286 17084489764618477003 13135573063792252125 4964072937475841995 7597718849031316479 7042594840180895146 17987358479323110700 8465666593302187398 7015901186090589438 3402286955377899527 13075606465017579030 17117884891743589040 15806822344278674735 876574171419250967 18251934786860988051 3182173606241537847 14584573671897427432 9903054049041757953 8164678496583993863 12044819068120837565 18006313447671059385 16063188453576193244 17570208293190981884 12931166443404004960 16085402412642764947 6619784710313939896 11973106751459386169 9835690948214080515 14870541718850810421 14741805481652461682 17128175644858965908 1388615388835037047 3718675071206623644 15515423372649223488 6124231451033683141 5238288608916660154 14560014483544022195 14028082221365119198 3007649635602062405 17536191729672646600 1509564736397746198 427323647919785596 6974439268164916260 17267528685433476082 1479060962069424552 16506309304173035451 11250351181166123080 5118247739414498779 12012929401153425410 11113872787265276790 17467070082058027876 17034891831801978307 710103445638283851 8142601793092663426 5879256838642053730 9576949082116356092 10800760274835547830 3975799140726097816 5585838044504026659 511528710790383360 957531819978377138 3109095927083118235 17072793581500980818 793334735082269282 11612307906235091082 6796594291129888261 7526389891911854605 16973961285285095690 6135197673584061370 453390440477096119 3852193620689654644 6116924680234592068 6776287099440416795 13733091306254193100 17544201381016596513 17337146955160772046 11748896225476479115 2219697472806328394 24866555345067998 13388933444358814884 9584726226856549951 7656558456255176653 5787544900567672291 448732455303935386 4352162639970308007 16419026320196976580 12959132581346349598 1687697335081802592 14903392336736081558 4793299941854642488 12839356709337957773 7479625840117807407 12615220703267736721 12333234643540818515 11902396003350918126 17798955652676150770 7063207086444429455 1489571342564068992 1982856063497816830 5273167681446716162 1164111783058049645 8772357221527660913 1718259857289760862 2827940945040696368 12410016769596178878 1836389993711843781 10369195570614712421 10945994899226109629 17133601637699911582 5770755371928576775 15069300270343747917 13018758803893726786 14129448934031718698 17226009973046315930 4961898435165997546 2991262830895852370 1468790825013664535 8782230113353896613 16583995687979742720 13134771083608717892 7701132709497744223 8024567388028472305 3799167533877752399 18360758499960685282 465387072384259468 9222627322230823947 6529482272935750349 7841555192233192322 15273613004155666104 10914679878606685336 12829255075856095137 3444331000496855844 11892972968391684541 9014790471487345914 16606718914094279248 12562051241063946556 11545470314490751133 10766557499389169840 5055004879002066714 3382546438039998264 16439533780933905516 6901584979076040379 11616287956611117101 3495353939981392765 9199405838037656326 13845107698255684533 7810286990973387619 6223098257918476370 287576535610022493 1056500526714573895 16613330509822690782 7627490359710435851 14286298603806108598 11703005629790119848 6347137127266459479 6405958606278611103 6704488787181955614 2132084124699170281 6419844132813098879 3156599075329530938 15319807379562067588 13038830745479857297 16676730023455485640 18294767330234134446 16012717847915052540 70478775701763710 2268952606110197801 14836334631799467502 12236544031347812318 768021855364928925 8864220574622081913 3410499850315104213 1942449084562927711 18233655874249391015 17779831999787496093 1310477184774118478 2628331880977004145 2941600034565336409 10579077325131695161 4155425342971489700 3034796159596745291 11254834836071081647 7261504018690084985 7396033941648022377 10831576222376991852 7982848703137972325 12341022470946829470 11480862734416784340 1342403009962188950 10866116369755087905 1864651111628246713 6989923191666812013 14856842786942785289 12614496651015532932 14982650941695569319 10590632169288157285 13012543587589306925 3525463982886819868 14205850903534495552 13115112112506010449 10485398447269759752 9339755736336193468 13963392641944205035 2569147527523410959 9928075272996269406 7084247045694426 15317700350431067848 4095625343327726386 16811583122797295781 16758408223522461015 14148653643521240563 6633778406087422546 13498315752453612381 385705128697121904 3312479699759251324 12696675894451871124 10857692962628620874 13973920590437295202 4774831848722610459 12700373447454717413 2581654840479111241 8387470217862902661 15732514896924153482 6032892826716330420 11086043971046869839 15882714252036325405 10388634202895047511 18424763860892818095 16085669654769192869 8543085230181379819 14882952899972398019 16538480354022137415 6182191855604575826 16297082899716951091 3155799805648865269 5937357048154552724 11825403486375373777 8811592391081968582 14308007043716912055 17540243812075241070 2692408253615989412 4669897064944894522 4910155840998258826 16025941571798802697 14824734688090595785 3519624255485230540 4226775430820775044 1341788275771529173 12083329888420683123 2645952897609142307 4525252417084941323 2386822391673603385 14168801687136251393 5965604274804674936 13877867869756351027 9340372214208874482 17168823154329940155 100661337158676177 15126950824848011383 7101856047815068845 4452788167477345014 1691629450208665653 1069514871028753498 13980576573763124365 9065961802199545393 10810108702480345395 14441018496883924919 5971448776502546408 16064704291449455720 14214027202190487468 16858197689970350714 2572164862756069877 452170163073235431 15998467101288643679 4815918074828367419 12073153290461900739 4406540939040821629 9401003753985222760 9965398469632984116 10320544592046741670 11204384424968022553 7420448997940677482 12467747999299048106 7250707251621709951 14343878086554199627 9356051231228749717 12865856463219391782 12548415334375066957 12982299356950904382 6998403076372063065 2937190171050964942 2003188388658685903 4329184145368152466 9748955054185346027 13804172287120994537 6061985383093849649 280
next_genome_id: 10100
next_species_id: 152
threshold: 6
innovations:
  next_node: 12
  next_innovation: 26
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 11, 24], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 9, 20], [4, 10, 22], [9, 6, 21], [10, 7, 23], [11, 7, 25]]
  splits: [[1, 7, 11], [4, 6, 9], [4, 7, 10]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.27766018603495485, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2582631569348774, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.37001017459535557, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9640878765341063, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.747363644724494, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8611714210014528, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11807306696518194, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9303856950941014, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.773037176963556, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.46716637487706025, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5714079051088773, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.698083454786226, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2687395939885543, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.569436507820385, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7326192217194452, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9037847235020229, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.181005404962872, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7547897781554398, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7122848052970698, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.20766942995517665, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8128866119835877, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9777414917043992, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5249745477404587, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1706191732463442, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2976648452838333, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7235986090892776, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5420229124088443, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6176972959544509, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.799645025326346, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4334460072771877, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.011436443668973506, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.08283522632479, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2737124649952913, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.389232364061392, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5279830601463797, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4064152974484261, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.9792154803818494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4394924503772105, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6719229242238616, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.11347217256249803, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8128866119835877, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2582631569348774, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.13803042675616678, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1706191732463442, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2976648452838333, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4600898607358202, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5420229124088443, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.3268040554634877, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2182545538652743, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5834723772692114, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6256637939679691, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.72908446309186, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4753106444800453, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.389232364061392, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5279830601463797, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6953190380383578, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.9792154803818494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4976262507739979, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.325329228971749, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.04107189148065134, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8128866119835877, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5985277736095895, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9381157773115331, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9640878765341063, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1509262441367953, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8532584368797487, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11807306696518194, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9303856950941014, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7468991445485746, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.048137586863161386, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8704615013011405, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.354667442363386, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.934242305536898, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.215292742862224, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0343778891902289, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8821585923614923, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.270538786258274, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.612200833398193, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.5691458478479685, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3519867499861408, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1474230390081923, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5697523487738854, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5249745477404587, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1706191732463442, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2976648452838333, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7235986090892776, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8275926140845604, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9303856950941014, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.799645025326346, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.041312374363846, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.10268146369637132, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.08283522632479, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9524230623722901, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.543086439497176, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5279830601463797, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4064152974484261, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.270538786258274, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0828768000389504, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.130547097334471, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.11347217256249803, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.27766018603495485, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2582631569348774, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.909869865100629, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1706191732463442, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2976648452838333, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7235986090892776, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4447480547054452, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.1102826199272218, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4826343002652618, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.46716637487706025, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6256637939679691, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.354667442363386, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8317047184134085, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.569436507820385, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7326192217194452, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9037847235020229, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.9792154803818494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7547897781554398, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7592137266264825, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.14186654560850315, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.08616113570397357, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2582631569348774, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.909869865100629, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9925256395278392, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5177660883985782, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4600898607358202, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4447480547054452, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.3268040554634877, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.10294630359878226, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.46716637487706025, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6256637939679691, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.834418712083293, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4753106444800453, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.569436507820385, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7326192217194452, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9037847235020229, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.181005404962872, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.46113113480910656, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8368197806880595, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.20766942995517665, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8128866119835877, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0160606214547108, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6029703763920706, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9640878765341063, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2976648452838333, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6956162488817864, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11807306696518194, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9303856950941014, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.505032892583462, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1253924790300371, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.010909122410461575, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.354667442363386, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0866793982158913, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.389232364061392, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5279830601463797, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.49825274876132675, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.865153134535745, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9002583335997232, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.130547097334471, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.11347217256249803, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8128866119835877, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5985277736095895, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1745223970422589, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9640878765341063, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.619283887052295, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6956162488817864, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11807306696518194, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9303856950941014, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2980064877766655, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.048137586863161386, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5714079051088773, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.468242056512359, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.934242305536898, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.854960164592299, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7922482590489566, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9037847235020229, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.270538786258274, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.024442287051294254, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1263149300280415, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.20766942995517665, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.29028423626006467, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9043546138505252, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7902651389167312, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.623085627733572, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18505397780231034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.7480504824966747, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5041806893717036, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9030345458458173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8183802136512113, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.320506664120148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0343403849820874, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7722226587870192, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8295579545652646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2968071637984675, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6145328994713004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.11733437791571, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.3196573292454543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5289989840481611, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8247786257349996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2431287006132141, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.29028423626006467, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9043546138505252, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9941814673931322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.623085627733572, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4209160344413895, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.409251883766884, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.003456828825647573, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9030345458458173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8183802136512113, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.320506664120148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2429697854177153, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.20120079775905375, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8295579545652646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2968071637984675, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1706339729955597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0358866980460517, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.7122352828647536, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5289989840481611, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8247786257349996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2431287006132141, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.29028423626006467, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9043546138505252, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9941814673931322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.623085627733572, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18505397780231034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.7480504824966747, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0434385531326131, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9030345458458173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8183802136512113, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.670758656588208, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0343403849820874, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6804346171828378, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8295579545652646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2968071637984675, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.422568965167387, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.6911580176175647, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.3196573292454543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5289989840481611, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8247786257349996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9660875601213219, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.29028423626006467, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0297573603287935, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4364132944988789, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.623085627733572, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18505397780231034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.6518509682107783, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0434385531326131, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4140530343193904, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8183802136512113, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.320506664120148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0134905358062845, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.20120079775905375, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8295579545652646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.003204813313682, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1706339729955597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0358866980460517, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.7090666253889686, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6209954073206599, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8247786257349996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2431287006132141, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.29028423626006467, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.960869935054869, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9941814673931322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3298527003605863, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18505397780231034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.7480504824966747, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0434385531326131, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0684196968412847, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8183802136512113, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4766534678696641, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9190536982255517, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.20120079775905375, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8295579545652646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2968071637984675, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7593930239555222, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.6713082596337325, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.3196573292454543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5289989840481611, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8247786257349996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2431287006132141, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.29028423626006467, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9043546138505252, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9941814673931322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.590687188154757, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18505397780231034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.7480504824966747, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0434385531326131, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9030345458458173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0725652588593357, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.320506664120148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0343403849820874, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1276562865844664, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8295579545652646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2968071637984675, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8463750823738296, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.5209936445564423, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.8704254852878384, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5289989840481611, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8247786257349996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1794916169140328, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10410175213202913, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.073228688155908, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2468775145743076, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.623085627733572, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.636212948490468, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.9863480136975062, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0434385531326131, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9030345458458173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8183802136512113, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5785834504264429, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0343403849820874, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.20120079775905375, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8295579545652646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3734273359724194, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1706339729955597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.1209630840953846, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.3196573292454543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.20563437853051575, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8247786257349996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2431287006132141, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.29028423626006467, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9043546138505252, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9941814673931322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.623085627733572, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18505397780231034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.107948344786178, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0434385531326131, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9030345458458173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8183802136512113, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3863409404684761, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0343403849820874, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.20120079775905375, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8295579545652646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2968071637984675, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1706339729955597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5239415661196172, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.905824960223419, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.41856162128717816, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8247786257349996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2431287006132141, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.29028423626006467, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4958815337717875, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9667404406898812, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3075960784630521, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18505397780231034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.7480504824966747, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0434385531326131, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9030345458458173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8183802136512113, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.320506664120148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0343403849820874, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.03775125482659791, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8295579545652646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2968071637984675, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1706339729955597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4990929095157164, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.3196573292454543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5289989840481611, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8247786257349996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2431287006132141, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.29028423626006467, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9043546138505252, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2389304873932074, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.33082996314717206, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18505397780231034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.7480504824966747, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0434385531326131, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9030345458458173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8183802136512113, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.33359280669131636, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0343403849820874, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.15786649878387837, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4982554007292437, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2968071637984675, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1706339729955597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0358866980460517, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.3196573292454543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.06539525044188443, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8247786257349996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7142780104634805, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.29028423626006467, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.16550962222071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9941814673931322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.623085627733572, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18505397780231034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.7480504824966747, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0434385531326131, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9030345458458173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8183802136512113, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.280832642971129, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.310044927238039, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.20120079775905375, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.18083616079519926, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2968071637984675, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1706339729955597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0358866980460517, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.3196573292454543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5289989840481611, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8247786257349996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2431287006132141, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.49912274112564364, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9043546138505252, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9941814673931322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.23083882886483814, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18505397780231034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.7480504824966747, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0434385531326131, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9030345458458173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7686150653945814, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.320506664120148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.497771955746364, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.20120079775905375, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8295579545652646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2968071637984675, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1706339729955597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0358866980460517, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.3196573292454543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5289989840481611, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6370925997792083, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7019618269341161, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.29028423626006467, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9043546138505252, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9941814673931322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.623085627733572, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.37850114312012395, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.222522732604577, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0434385531326131, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5129809033897483, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8183802136512113, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.320506664120148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.40036082416305785, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.09095016979959807, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8295579545652646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2968071637984675, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1706339729955597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0358866980460517, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.3196573292454543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3301764433464744, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8247786257349996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2431287006132141, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.29028423626006467, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9043546138505252, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9941814673931322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.623085627733572, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18505397780231034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.7480504824966747, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0434385531326131, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9030345458458173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8183802136512113, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.320506664120148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3245844059963447, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.20120079775905375, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8295579545652646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2968071637984675, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9828633040391799, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0358866980460517, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.3196573292454543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5289989840481611, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8658539790248478, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2431287006132141, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.29028423626006467, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9043546138505252, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9737009673005614, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.22592459172874246, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18505397780231034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.7480504824966747, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0434385531326131, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9030345458458173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0039050750027383, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.320506664120148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0343403849820874, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.20120079775905375, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8295579545652646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.775841889086577, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1706339729955597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4764917654420169, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.3196573292454543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5289989840481611, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8247786257349996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.32153210757241657, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.29028423626006467, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9043546138505252, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9941814673931322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.15090007807405414, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18505397780231034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.073291226525306, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0434385531326131, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9030345458458173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8183802136512113, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.320506664120148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8173055214268138, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.20120079775905375, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8295579545652646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4336814096467476, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.21137202963773, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4683278548811702, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.3196573292454543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5289989840481611, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8514459742443828, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2431287006132141, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.29028423626006467, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7931099837114917, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.24446149860122, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.623085627733572, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18505397780231034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.7480504824966747, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0434385531326131, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9030345458458173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.09837224219618257, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6212545942097997, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0343403849820874, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.20120079775905375, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6467343283721545, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2968071637984675, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1706339729955597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0358866980460517, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.3196573292454543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5289989840481611, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7194470986803426, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.235658785596836, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.29028423626006467, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7835592388425123, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9941814673931322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.623085627733572, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18505397780231034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.725309537272808, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.286383756152989, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9030345458458173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8183802136512113, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.320506664120148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0343403849820874, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14045064524362783, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8295579545652646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2968071637984675, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9699675332446809, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0358866980460517, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.3196573292454543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5289989840481611, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8247786257349996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2431287006132141, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.29028423626006467, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5958167872660927, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9941814673931322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.623085627733572, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18505397780231034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.7480504824966747, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0434385531326131, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9030345458458173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8183802136512113, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.320506664120148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0343403849820874, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.20120079775905375, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8295579545652646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2968071637984675, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1706339729955597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0358866980460517, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.3196573292454543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5289989840481611, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.464095989111684, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2431287006132141, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2581960481897627, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9043546138505252, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7015478756874018, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.623085627733572, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6310089235679534, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.7480504824966747, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0434385531326131, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9712904306373723, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8183802136512113, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.320506664120148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0343403849820874, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.20120079775905375, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8295579545652646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2968071637984675, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1858584004105512, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.72303646547629, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.619331498458747, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5289989840481611, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8247786257349996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2431287006132141, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.29028423626006467, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9043546138505252, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9208463640284825, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.623085627733572, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18505397780231034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.7480504824966747, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0434385531326131, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9030345458458173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9751495399958504, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.320506664120148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2829896868316488, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.20120079775905375, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8295579545652646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2968071637984675, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1706339729955597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0358866980460517, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.3196573292454543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5289989840481611, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8247786257349996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2431287006132141, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.29028423626006467, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7383931411458144, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9941814673931322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.12027189085376833, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.42439940687441835, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.7480504824966747, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0434385531326131, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9030345458458173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8183802136512113, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.320506664120148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0343403849820874, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.12051496552514297, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.297633849315585, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.626367836436069, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1706339729955597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0358866980460517, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.3920092268818944, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5289989840481611, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8247786257349996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2431287006132141, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.29028423626006467, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9043546138505252, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9187804717753423, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06274080912713464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.427312025461291, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.238466430949132, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0434385531326131, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8911751360939852, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8183802136512113, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.320506664120148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.142278958624492, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.24300829268289673, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8295579545652646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2968071637984675, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8497125118753602, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9867827810311092, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.3196573292454543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5289989840481611, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8247786257349996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0135787477024734, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.29028423626006467, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9043546138505252, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.647623855615427, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.623085627733572, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18505397780231034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.7480504824966747, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0434385531326131, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5538454102167187, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8183802136512113, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1347247883066296, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0343403849820874, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.20120079775905375, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8295579545652646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2968071637984675, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4360165151193798, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0358866980460517, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.3196573292454543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.961038925210639, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6313217824358799, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2431287006132141, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.29028423626006467, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9043546138505252, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9941814673931322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.623085627733572, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18505397780231034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.7480504824966747, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0434385531326131, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.881698891152026, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.40240524624108565, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.320506664120148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.102059846322401, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.07332368150000812, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8295579545652646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5929519599565367, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1706339729955597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2316551164614995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.1494245276501984, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5289989840481611, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8247786257349996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2431287006132141, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.29028423626006467, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9043546138505252, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9941814673931322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5203004646944973, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.40601967490971963, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.7480504824966747, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0434385531326131, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9030345458458173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9883834541935839, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9417482174935148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0343403849820874, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.26990465591909574, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8295579545652646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2825087718409813, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5207010424455634, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0358866980460517, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.7250455381631156, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7045276339999689, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8247786257349996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2431287006132141, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.29028423626006467, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9043546138505252, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9544446575548975, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.623085627733572, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3492765027211502, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.9390808023682817, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5545373204789477, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9030345458458173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8183802136512113, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.320506664120148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0343403849820874, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.20120079775905375, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8295579545652646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2968071637984675, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0942815872823277, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0358866980460517, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.3196573292454543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5289989840481611, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8247786257349996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6612206318134424, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.29028423626006467, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9043546138505252, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5949326117048961, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8891980398524273, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2024536015430273, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.37325798415159, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0434385531326131, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9402288128620141, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8183802136512113, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.320506664120148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0343403849820874, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.20120079775905375, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8295579545652646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2968071637984675, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.246598496542853, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0358866980460517, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.2635176700267734, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5289989840481611, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.25359201745937476, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2431287006132141, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.15673445014713094, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9043546138505252, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9941814673931322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4343364400133996, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18505397780231034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.7480504824966747, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0434385531326131, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9030345458458173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.0755781529455668, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.320506664120148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0343403849820874, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.20120079775905375, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8295579545652646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2968071637984675, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6132320746586397, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.247995703712264, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.2341078384387996, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0083854361060383, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7676629317991364, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2431287006132141, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.29028423626006467, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9043546138505252, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9941814673931322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.623085627733572, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18505397780231034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.7480504824966747, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0434385531326131, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9030345458458173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8183802136512113, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1098703284554599, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1440487869536564, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.20120079775905375, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5563964437789746, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2968071637984675, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1706339729955597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0358866980460517, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.3196573292454543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2399423210375845, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0331959663463732, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7453898114354711, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.29028423626006467, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9043546138505252, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2266251432798319, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.623085627733572, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18505397780231034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.7480504824966747, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.111745545041432, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9030345458458173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8183802136512113, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7303522321936512, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0343403849820874, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.20120079775905375, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8295579545652646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2841951656970805, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1706339729955597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0358866980460517, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.3196573292454543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5289989840481611, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8247786257349996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2431287006132141, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.29028423626006467, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1236436700907264, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9941814673931322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.623085627733572, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5428411183793268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.7480504824966747, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0434385531326131, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0316759669102569, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8183802136512113, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.320506664120148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0343403849820874, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.20120079775905375, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8295579545652646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2968071637984675, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1706339729955597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0358866980460517, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.3196573292454543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5289989840481611, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.540296803524029, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2431287006132141, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5022458875499558, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9043546138505252, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9941814673931322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.623085627733572, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8077998257122069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.7480504824966747, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0434385531326131, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9030345458458173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8183802136512113, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.320506664120148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0343403849820874, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.20120079775905375, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.19321150539114706, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2968071637984675, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1706339729955597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9382246686543663, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.3196573292454543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6088750149881869, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8247786257349996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5786764878414945, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6311725944848448, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7535832088143504, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.25099335497478387, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.387135554384313, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9232227390394043, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.759263872272721, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.30550626889015653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8879091915265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7842483076281488, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2080611223642193, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.36790401087740365, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.302292057332301, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.46764859285239607, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5843114020283404, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7327730953295771, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4502437281830665, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5146266608717156, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3986588669433537, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8357417386966177, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.351425651602582, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6311725944848448, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0402416902854434, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7500877529832519, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.744024387866365, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7575927926927892, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.021523080763305558, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.30550626889015653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.466617835672614, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.667581845455707, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.46716637487706025, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6942925443303618, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.037808822101607, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.539474805144899, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.0587898369276707, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5642152588137394, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.5058789842023774, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.461442842602329, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.061863959444604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0769972084021078, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.25018222142930047, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6311725944848448, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0402416902854434, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7500877529832519, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6064758370508603, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7575927926927892, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1418943493746978, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9033661423777745, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4761236493628458, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4276955974178975, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8296704081376005, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7466126207381114, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.950488289044619, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2687395939885543, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.0587898369276707, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5642152588137394, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4502437281830665, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.2558824243675963, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.061863959444604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8357417386966177, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.25018222142930047, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5482684805265828, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7535832088143504, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7500877529832519, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.387135554384313, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7575927926927892, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.021523080763305558, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.30550626889015653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9202113776079164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2508768599251816, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2080611223642193, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6942925443303618, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.302292057332301, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2149955192904354, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.244355415120608, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7327730953295771, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4502437281830665, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.2558824243675963, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.061863959444604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8357417386966177, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.25018222142930047, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.011070323721752762, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.145114524595878, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.725484301556664, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.744024387866365, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1065217139943263, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.003952484814349955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2649763627777721, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0288616792603635, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5343261324959485, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.46716637487706025, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.076020035612527, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.257201930752365, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2514980589671893, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2901053049904783, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2102187037758505, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.6276164677911433, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.625949150233486, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3325092172638973, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8357417386966177, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1663228267226923, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6311725944848448, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.486355290251542, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6791245012885703, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1779830628383454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5165033557176643, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.759263872272721, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6304893323776852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8879091915265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7842483076281488, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.32623930008795976, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.36790401087740365, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.257201930752365, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2687395939885543, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2901053049904783, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9805140170985324, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4502437281830665, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5146266608717156, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0684811430167462, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8357417386966177, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1663228267226923, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6311725944848448, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0402416902854434, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7500877529832519, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.624473959326619, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7575927926927892, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.759263872272721, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9033661423777745, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8879091915265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4276955974178975, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.46716637487706025, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4802530852615436, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6499568733959349, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.35576742403142175, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.0587898369276707, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5642152588137394, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7958010333598424, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3616434397655601, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.061863959444604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8357417386966177, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.351425651602582, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4314721192173074, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0958645861873286, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8859349892687964, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.840523777629871, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8212221853562174, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 5.240888596091423, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8873870476976372, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9245080482220743, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.18567368934743111, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2682254237778658, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4281926628844911, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7481982453321536, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5634444788525648, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.520984805220989, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5779482428385834, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3879656502011355, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -7.044551653124106, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8320703030532979, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5254082365857123, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4738698956496465, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4314721192173074, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.149980652567313, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1927238287698037, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5096651065292082, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8212221853562174, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 5.683995291821313, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8873870476976372, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9245080482220743, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7531133361891428, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4352241230771807, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.198415933264398, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.8872932795615776, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5676777882418167, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.751382206792464, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8892630471424359, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3879656502011355, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -6.8139771415251955, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8320703030532979, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3674119033177946, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9810429058565003, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8341023962542706, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.1836215246033124, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8859349892687964, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.840523777629871, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4858971618925052, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 5.651114628734265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7643129199599608, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.13441427785006765, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.18567368934743111, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7923386239695344, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9157249402251963, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.5343228397303856, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.31852485577657, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.922827471951748, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5860973341375052, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3879656502011355, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -6.8139771415251955, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9341501293646123, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6786177890518026, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5201997030904874, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4314721192173074, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.867778628184543, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7166400121624958, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.840523777629871, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9855359525570173, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.693798043718778, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8592445074515571, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8382616063789914, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9467005002928313, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7923386239695344, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.73314400899565, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.575069929865755, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.20918927752298627, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.627198402040296, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.10525468651263836, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.37978364596428404, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -5.508808652033809, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04935165707350864, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.57262309450664, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.832933401113415, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4314721192173074, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.867778628184543, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7166400121624958, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.840523777629871, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9855359525570173, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 6.022079557177416, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8592445074515571, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.17680204530957905, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.42888716218381856, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4352241230771807, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4782851473244323, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.575069929865755, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.20918927752298627, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.751382206792464, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.944084732707605, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3879656502011355, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -5.677681357641605, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8320703030532979, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.57262309450664, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.832933401113415, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4314721192173074, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.867778628184543, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8859349892687964, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7123146208095452, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5772015651434441, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 5.885203955817416, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8592445074515571, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.13441427785006765, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5844390547910381, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.23016052995221292, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2487453591843058, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6383771461493626, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4268779899558578, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.751382206792464, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.20633633057104012, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8979346956728055, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -4.845351257042245, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0423511910146521, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.176456019303433, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4740768920967204, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4314721192173074, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0958645861873286, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8859349892687964, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0196525783790606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5577131534940576, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 5.5481901083462954, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8592445074515571, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3158143151945586, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5844390547910381, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7923386239695344, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4281926628844911, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.0814909486494946, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.68366837231391, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6756960447103766, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5779482428385834, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3879656502011355, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -6.623035517810447, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04935165707350864, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.57262309450664, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0860188152973023, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4314721192173074, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.149980652567313, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8859349892687964, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7123146208095452, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8212221853562174, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 5.499879135210168, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8873870476976372, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4455219934938506, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.18567368934743111, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.24944126734048566, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2487453591843058, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7481982453321536, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.31852485577657, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.8904629271227766, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2415724249385922, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3754920261481096, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -7.044551653124106, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3051622443143184, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0066809279366464, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4738698956496465, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4314721192173074, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8248794114453628, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8859349892687964, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.840523777629871, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5772015651434441, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 5.582517460164543, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.44582373665743263, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.13441427785006765, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19032794862871988, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2682254237778658, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4281926628844911, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.4118630199030333, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.31852485577657, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.751382206792464, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.20633633057104012, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3879656502011355, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -6.200728093370382, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8320703030532979, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0066809279366464, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4738698956496465, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4314721192173074, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.149980652567313, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8859349892687964, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3303630500746414, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8212221853562174, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 6.022079557177416, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8873870476976372, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7953979640229234, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7531133361891428, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3954918513990684, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4782851473244323, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.0014427304034035, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5676777882418167, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.751382206792464, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5779482428385834, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.48629542128741166, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -6.036052799138815, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8320703030532979, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8458674501080614, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9810429058565003, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4314721192173074, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.867778628184543, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7312167737268267, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7123146208095452, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.513650985242502, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 5.5481901083462954, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8592445074515571, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.13441427785006765, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5844390547910381, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7923386239695344, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.73314400899565, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.5343228397303856, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.20918927752298627, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.751382206792464, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.20633633057104012, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5103139364308384, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -5.508808652033809, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3051622443143184, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7665530599778739, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.73129559952127, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4314721192173074, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7372900315988358, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8859349892687964, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7011463900977855, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3149376326629114, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 5.462570503463132, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8592445074515571, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7648827975600099, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13100550006703338, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.47682470204274163, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.73314400899565, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.073582322601566, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4268779899558578, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.520984805220989, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.20633633057104012, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8979346956728055, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -4.845351257042245, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.21710103562704353, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2658222351710961, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4611835970418379, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8021621057049036, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0958645861873286, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8859349892687964, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.840523777629871, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8212221853562174, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 5.748249586903734, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8873870476976372, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5551849480109015, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.18567368934743111, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2682254237778658, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4281926628844911, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7481982453321536, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5634444788525648, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.1784236631073663, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6465354345407472, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0155017362642154, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -7.044551653124106, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.359733762212373, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5254082365857123, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4738698956496465, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5725821593143758, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.149980652567313, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8859349892687964, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7123146208095452, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3149376326629114, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 5.651114628734265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8592445074515571, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3694188935225612, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5844390547910381, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7923386239695344, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.73314400899565, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6383771461493626, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4268779899558578, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2778450488870865, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.20633633057104012, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8979346956728055, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -5.508808652033809, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.26024362643670057, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0066809279366464, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.832933401113415, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4314721192173074, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.149980652567313, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8859349892687964, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7123146208095452, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8212221853562174, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 5.651114628734265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8873870476976372, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9245080482220743, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7531133361891428, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7923386239695344, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4782851473244323, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.5343228397303856, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5676777882418167, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.751382206792464, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5779482428385834, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8979346956728055, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -6.8139771415251955, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8320703030532979, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0066809279366464, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4740768920967204, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3379067837949282, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.739362980706122, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9941814673931322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.23448230164040218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18505397780231034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.9062897227326467, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.449572893135601, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9030345458458173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8183802136512113, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.320506664120148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0663382070813936, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.20120079775905375, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8295579545652646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.271383297055608, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1706339729955597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.945623080038663, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.3196573292454543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5289989840481611, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8247786257349996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2431287006132141, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.12506820813673192, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.152722114845561, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9941814673931322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.23448230164040218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20676150237876326, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.130005696818343, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.449572893135601, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8699750463910815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.06589670795898228, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.320506664120148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0663382070813936, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.278404585797951, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8295579545652646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.271383297055608, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1706339729955597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.945623080038663, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.943547306356994, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.632615959280804, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8247786257349996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2431287006132141, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.12506820813673192, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.739362980706122, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9941814673931322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.23448230164040218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18505397780231034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.784505172445236, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.0120971769272473, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9030345458458173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8183802136512113, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.320506664120148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.21765255744126777, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14346543527864097, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7274722307696015, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.932253552574728, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1706339729955597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.945623080038663, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.943547306356994, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6845987515644956, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8247786257349996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2431287006132141, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3521219281859747, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.42954082979026, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9941814673931322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2763509222160558, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18505397780231034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.342768146529309, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8845954591015672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8699750463910815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8183802136512113, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.320506664120148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0663382070813936, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.20120079775905375, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05293575657459315, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.271383297055608, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.40052108264509545, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.312909794841857, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.943547306356994, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7869266706725939, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8247786257349996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2431287006132141, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.12506820813673192, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8863159713126222, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9941814673931322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14681225275618992, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18505397780231034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.9062897227326467, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.449572893135601, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19240691848006863, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8183802136512113, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.001232664795098537, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0663382070813936, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.20120079775905375, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8295579545652646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.271383297055608, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1706339729955597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.087917805439798, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.4073033329727185, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5289989840481611, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8574642700222774, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9894906637596929, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.27699919407030116, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5981109171986438, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.583784180611242, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.23448230164040218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18505397780231034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.9062897227326467, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.449572893135601, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2073538122080596, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8183802136512113, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.320506664120148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0663382070813936, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14346543527864097, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8295579545652646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.271383297055608, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1706339729955597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.945623080038663, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.675360851617969, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5289989840481611, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8247786257349996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2431287006132141, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.12506820813673192, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3798876860595244, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9941814673931322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.23448230164040218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18505397780231034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.9062897227326467, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.449572893135601, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8579274390540099, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8183802136512113, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.320506664120148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6504923260688008, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14346543527864097, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8295579545652646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.464960355888866, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9744193683312692, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.945623080038663, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.943547306356994, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3054450431930853, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8247786257349996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9714151131191762, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7950252586718183, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.739362980706122, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9941814673931322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4992573180212826, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4893240992071022, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.9062897227326467, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.449572893135601, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5535422341759925, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.37143425762437293, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.008204274832404601, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.356939266483466, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.20120079775905375, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8295579545652646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8844320591498487, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1706339729955597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.945623080038663, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.3196573292454543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2908260885445332, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1127710599237188, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2431287006132141, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3379067837949282, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.739362980706122, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9941814673931322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.23448230164040218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18505397780231034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.9062897227326467, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.449572893135601, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9030345458458173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8183802136512113, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.320506664120148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0663382070813936, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.18335593241645087, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4053381614375446, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4044170112969812, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1706339729955597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.945623080038663, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.575753966504774, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.665170285406529, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5505048428299413, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2431287006132141, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4330837668686067, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3337051099724446, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9941814673931322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.23448230164040218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16708800393334006, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.9062897227326467, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.449572893135601, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9030345458458173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8183802136512113, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.880314771355281, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0663382070813936, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.28931928660512835, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8295579545652646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.271383297055608, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1706339729955597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2620934093664957, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -4.110812546984482, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5289989840481611, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8247786257349996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2431287006132141, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.12506820813673192, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1186428986835315, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9941814673931322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.23448230164040218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.13626434769440235, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.9062897227326467, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.449572893135601, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8699750463910815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2534901809899353, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14928040507245416, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.18735847828569896, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7534925028240508, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8295579545652646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.271383297055608, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1706339729955597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.945623080038663, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.943547306356994, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5289989840481611, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8247786257349996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2431287006132141, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3379067837949282, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.739362980706122, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9941814673931322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6462069062012068, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18505397780231034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.7727121239161097, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.449572893135601, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9030345458458173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8183802136512113, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7549341966713332, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0663382070813936, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.20120079775905375, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8295579545652646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.271383297055608, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2319456426006248, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9127065000141186, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.3196573292454543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5289989840481611, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8247786257349996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2431287006132141, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3745772303097472, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.739362980706122, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.886437609339552, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.23448230164040218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.12258855411050318, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.6576782318058862, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.449572893135601, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2825028751849992, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8183802136512113, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.320506664120148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0663382070813936, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.20120079775905375, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8295579545652646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.271383297055608, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1706339729955597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.945623080038663, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.3196573292454543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.43715273205906025, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8247786257349996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5403657352025082, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.12506820813673192, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.79322736918741, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9941814673931322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.739646550838984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18505397780231034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.9062897227326467, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.34207853892959483, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8699750463910815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8183802136512113, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.320506664120148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0663382070813936, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14346543527864097, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9364898108578276, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.271383297055608, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1706339729955597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.945623080038663, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -4.2038694409430954, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5289989840481611, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8247786257349996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2431287006132141, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3379067837949282, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.739362980706122, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.113202489038133, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.23448230164040218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18505397780231034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.531754295936603, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.449572893135601, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5743151991212585, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2182293437207319, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9373721717840444, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8429303521541629, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.20120079775905375, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8295579545652646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.271383297055608, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1706339729955597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8908345198955643, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5560586703210522, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5289989840481611, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8247786257349996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2431287006132141, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3379067837949282, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.739362980706122, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8031203908759252, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.23448230164040218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18505397780231034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.9062897227326467, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.449572893135601, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9030345458458173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8183802136512113, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.320506664120148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0663382070813936, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3628827022673373, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8295579545652646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.271383297055608, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1706339729955597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.945623080038663, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.7037521131895295, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5638164196098983, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8252968904666582, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2431287006132141, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.12506820813673192, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.739362980706122, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9941814673931322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.23448230164040218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21280706556572548, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.9062897227326467, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.449572893135601, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3938092387257029, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8183802136512113, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.320506664120148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6352514358950239, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14346543527864097, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8295579545652646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.271383297055608, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1706339729955597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.0329306830332361, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.943547306356994, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5289989840481611, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3321276853544411, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2431287006132141, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.12506820813673192, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.739362980706122, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9941814673931322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.23448230164040218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18505397780231034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.951865651184213, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5214075456545301, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8699750463910815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8183802136512113, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.320506664120148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0663382070813936, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14346543527864097, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8295579545652646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.271383297055608, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1706339729955597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.945623080038663, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.943547306356994, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5289989840481611, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8247786257349996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.551268871747796, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.047777788058035287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.739362980706122, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9941814673931322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.23448230164040218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9630090802428939, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.9062897227326467, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0986104533724976, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3328498782739199, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8183802136512113, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.320506664120148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0663382070813936, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.20120079775905375, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.600698032105637, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.271383297055608, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1706339729955597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.945623080038663, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.943547306356994, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5289989840481611, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8247786257349996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2431287006132141, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3379067837949282, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.739362980706122, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7938697979650917, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.23448230164040218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18505397780231034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.9062897227326467, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.449572893135601, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9030345458458173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8183802136512113, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.320506664120148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0663382070813936, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.20120079775905375, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6144684749434417, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.271383297055608, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7351187517646919, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5725728626598583, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.5603314861515956, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5289989840481611, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8247786257349996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8486525039114686, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.12506820813673192, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.22255647546831, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9941814673931322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.23448230164040218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18505397780231034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.9062897227326467, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.449572893135601, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9030345458458173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8183802136512113, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3391872147891977, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4048442908324241, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14346543527864097, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8295579545652646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.271383297055608, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.623997387144593, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.945623080038663, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.943547306356994, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6029757109712226, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8247786257349996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2431287006132141, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.12506820813673192, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.06304625897299099, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8424889472605885, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.23448230164040218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3229963870046043, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.8292206214384805, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.449572893135601, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4209209302426788, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8183802136512113, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.320506664120148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0663382070813936, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14346543527864097, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8506004713406755, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.271383297055608, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1706339729955597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.945623080038663, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.943547306356994, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5289989840481611, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8247786257349996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2431287006132141, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8128866119835877, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8769605057016772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.01719554114904681, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9640878765341063, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.241142822308932, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8000399233299094, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11807306696518194, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.842923985424953, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1887897626911796, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.46716637487706025, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5714079051088773, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.6134032671518503, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1029099310687476, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.854960164592299, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.44165018660400923, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9037847235020229, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.270538786258274, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.024442287051294254, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.393550385958412, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.11109524758417492, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8128866119835877, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2582631569348774, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.01719554114904681, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9640878765341063, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.747363644724494, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6860633946452988, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11807306696518194, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.842923985424953, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7172873348945006, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13122959394041978, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.808576882024397, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.607624644231254, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8049768868291647, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.854960164592299, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.44165018660400923, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5091256307345474, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.270538786258274, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7547897781554398, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7122848052970698, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.20766942995517665, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8128866119835877, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9668755141381324, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8658087019515668, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.606523751808005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3527486414189718, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4600898607358202, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3192119667727123, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.515037516203768, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1887897626911796, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.46716637487706025, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5714079051088773, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16082407595234693, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1214491284161075, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.569436507820385, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7326192217194452, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9037847235020229, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.181005404962872, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7547897781554398, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7122848052970698, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.20176204537114348, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.27766018603495485, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8769605057016772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.06581883753580466, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9640878765341063, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.241142822308932, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.177703171090645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11807306696518194, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.515037516203768, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7172873348945006, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.46716637487706025, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5714079051088773, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.6134032671518503, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.20311542912018749, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.569436507820385, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.44165018660400923, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3171001791351322, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.6997004400035403, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.024442287051294254, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.9031261177457517, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.20766942995517665, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.27766018603495485, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.030289427939858, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8735172454117671, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.606523751808005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.06836532967741082, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4600898607358202, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11807306696518194, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.515037516203768, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7172873348945006, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.46716637487706025, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5153786181530124, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.834418712083293, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1214491284161075, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3716467335953797, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7326192217194452, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8444096733090283, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.181005404962872, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7547897781554398, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7122848052970698, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.20766942995517665, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.27766018603495485, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.701136287045689, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.01719554114904681, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.606523751808005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.241142822308932, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.23165267688249558, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11807306696518194, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9894397605719552, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1887897626911796, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.46716637487706025, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5153786181530124, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.927162375052818, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1029099310687476, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.854960164592299, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.44165018660400923, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5091256307345474, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0974401163689618, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5835388750543656, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.92118781891558, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.11109524758417492, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2837545481123622, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9571383006463587, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9765416936687925, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6938598249431454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2115923186759643, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2633875492625801, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1748249841509877, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.13983622461053724, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.00753212087824684, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4715914185255591, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5566811846288213, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.843926028655477, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.15038122107385624, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.9056532169433607, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5101296639640617, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.28082759483143127, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3249032127510447, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.0082332465576442, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.161013743302326, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.21481823482843598, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6278280125031983, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7388113247882975, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9765416936687925, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6938598249431454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2115923186759643, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2633875492625801, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6932106840423667, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7269884005842829, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.00753212087824684, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.31250503907530514, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5566811846288213, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.843926028655477, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.15038122107385624, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.9056532169433607, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5101296639640617, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.28082759483143127, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3249032127510447, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.0082332465576442, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.161013743302326, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.21481823482843598, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.14491400550726952, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2459890705215773, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9030896081292762, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1706191732463442, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2115923186759643, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14506082147536237, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.014621729745769085, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7207523247346711, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.00753212087824684, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.34383922913644605, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.9331887798523602, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.408416940459806, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2687395939885543, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.9056532169433607, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5101296639640617, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.40710175905415613, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5146266608717156, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.0142965968875166, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5790163011682703, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4168001355744557, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2670088256491121, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9571383006463587, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9765416936687925, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1706191732463442, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.01019299962654, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2633875492625801, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5585079839009262, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7207523247346711, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.00753212087824684, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.34383922913644605, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8705133937324103, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.408416940459806, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2687395939885543, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.9056532169433607, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.060733045118589235, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.40710175905415613, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3249032127510447, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.0082332465576442, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5790163011682703, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.21481823482843598, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3379067837949282, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9779693634519708, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9941814673931322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.23448230164040218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18505397780231034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.9062897227326467, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.449572893135601, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9030345458458173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8183802136512113, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.18498144952694884, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0663382070813936, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.20120079775905375, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8295579545652646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3198151101397526, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1706339729955597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.945623080038663, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.3196573292454543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5289989840481611, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8247786257349996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2431287006132141, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1566109322645035, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1096716784226068, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6921157917026042, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.81573546004148, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5037439444322758, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.7480504824966747, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1238529931114583, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9030345458458173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8183802136512113, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.320506664120148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.585823229997873, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.20120079775905375, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.415330046420219, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.271383297055608, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1706339729955597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0358866980460517, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.3196573292454543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5289989840481611, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8247786257349996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2431287006132141, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.88901643433814, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.140571733911459, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0944400213520535, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.23448230164040218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18505397780231034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.9062897227326467, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.449572893135601, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9030345458458173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.03905344779836373, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7315470461185675, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0663382070813936, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.20120079775905375, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8295579545652646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.271383297055608, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1706339729955597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.7200486965977, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.3196573292454543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5289989840481611, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8247786257349996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2431287006132141, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.27780474574439395, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.140571733911459, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9941814673931322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.23448230164040218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18505397780231034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.9062897227326467, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.449572893135601, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8525205016690589, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8183802136512113, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.320506664120148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0663382070813936, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.20120079775905375, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8295579545652646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.271383297055608, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1706339729955597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.7200486965977, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.015980756794552, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5289989840481611, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8247786257349996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2431287006132141, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 4
    created: 0
    members: [10001, 10002, 10003, 10004, 10005, 10007, 10008, 10086, 10087]
    representative:
      id: 9987
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.8128866119835877, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.9777414917043992, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.6554164816885515, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.2862242791522831, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.4388240579640821, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.7235986090892776, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.009245340425871, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.9303856950941014, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.799645025326346, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.5834723772692114, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.10268146369637132, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 4.354667442363386, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.8317047184134085, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.389232364061392, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.8576658722619819, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.4064152974484261, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -3.270538786258274, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.0828768000389504, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.1561806291084533, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.14186654560850315, enabled: true}
  - id: 125
    best_fitness: 10
    last_improved: 85
    created: 84
    members: [10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10096, 10097, 10098, 10099]
    representative:
      id: 9929
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.4720346904263927, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.739362980706122, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.9941814673931322, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.47877654883276644, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.18505397780231034, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 4.177522495663727, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.0434385531326131, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.7050965425676796, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.8183802136512113, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.320506664120148, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.0663382070813936, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.12176321093239761, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.8295579545652646, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.271383297055608, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.1706339729955597, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 2.0358866980460517, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -3.3196573292454543, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.1685078807004577, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.8247786257349996, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.2431287006132141, enabled: true}
  - id: 132
    best_fitness: 10
    last_improved: 90
    created: 87
    members: [10000, 10006, 10042, 10043, 10044, 10045, 10046, 10047, 10048]
    representative:
      id: 9903
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.6311725944848448, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.7535832088143504, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.25099335497478387, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.387135554384313, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.9232227390394043, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.759263872272721, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.30550626889015653, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.8879091915265, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.7842483076281488, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.2080611223642193, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.36790401087740365, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.302292057332301, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.46764859285239607, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.5843114020283404, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.7327730953295771, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.4502437281830665, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.5146266608717156, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.3986588669433537, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.8357417386966177, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.351425651602582, enabled: true}
  - id: 139
    best_fitness: 10
    last_improved: 90
    created: 90
    members: [10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063]
    representative:
      id: 9958
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.5725821593143758, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.8553830203115933, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.8859349892687964, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.840523777629871, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.8212221853562174, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 6.044237753923244, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.45517282326464387, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.7648827975600099, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.18567368934743111, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.7923386239695344, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.73314400899565, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.3205159608136956, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.5634444788525648, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.317268746669578, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.5779482428385834, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.2693359594641893, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -5.508808652033809, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -2.08047428158365, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.5002176609978515, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.4740768920967204, enabled: true}
  - id: 144
    best_fitness: 10
    last_improved: 97
    created: 96
    members: [10088, 10089, 10090, 10091]
    representative:
      id: 9977
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.8128866119835877, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.8769605057016772, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.01719554114904681, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.9640878765341063, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.241142822308932, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.8000399233299094, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.11807306696518194, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.842923985424953, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.1887897626911796, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.46716637487706025, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.5714079051088773, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 3.6134032671518503, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.1029099310687476, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.854960164592299, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.44165018660400923, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.9037847235020229, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -3.270538786258274, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.024442287051294254, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.393550385958412, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.11109524758417492, enabled: true}
  - id: 148
    best_fitness: 3.7573628702263067
    last_improved: 99
    created: 98
    members: [10092, 10093, 10094, 10095]
    representative:
      id: 9990
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.2837545481123622, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.9571383006463587, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.9765416936687925, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.6938598249431454, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.2115923186759643, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.2633875492625801, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.1748249841509877, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.13983622461053724, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.00753212087824684, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.4715914185255591, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.5566811846288213, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.843926028655477, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.15038122107385624, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.9056532169433607, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.5101296639640617, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.28082759483143127, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.3249032127510447, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 3.0082332465576442, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.161013743302326, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.21481823482843598, enabled: true}
champion:
  fitness: 10
  generation: 4
  genome:
    id: 495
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
      - {innovation: 0, source: 0, target: 5, weight: -0.7154724532022283, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16842772207783496, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9758396148832427, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7934105579718683, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8143682691901567, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6906561795117242, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.33573602144350434, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.46200827307246034, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.22388090670642313, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5577990835891088, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7171292555476915, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.1537456569883454, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2271358270439935, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8566324555610094, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.49006654293808993, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.43560668565919286, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9077020431041463, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.751475455661905, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5782808221459098, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5638762465532483, enabled: true}
history:
  - [0, 4.992155354079784, 0.07072379862667398, 0.5345490270426279, 0, 88, 4, 6, 20, 0]
  - [1, 5.045234774094885, 0.1476648721367901, 0.7426410512721179, 0, 172, 5, 6, 20, 0]
  - [2, 5.045234774094885, 0.17998793721605216, 0.762664757765309, 0, 211, 1, 6, 20, 0]
  - [3, 5.045234774094885, 0.08276831953659414, 0.5303060660129354, 0, 300, 3, 6, 20, 0]
  - [4, 10, 0.196005774595006, 1.1491904084695497, 0, 495, 1, 6, 20, 0]
  - [5, 10, 0.13698647532232164, 1.0220799014707083, 0, 500, 1, 6, 20, 0]
  - [6, 10, 0.1773741933950361, 1.0494995282225568, 0, 600, 2, 6, 20, 0]
  - [7, 10, 0.21222032688648562, 1.1019491413958324, 0, 700, 2, 6, 20, 0]
  - [8, 10, 0.1721995232951038, 1.048822058139897, 0, 800, 5, 6, 20, 0]
  - [9, 10, 0.5894417206142974, 1.8869757185142628, 0, 900, 3, 6, 20, 0]
  - [10, 10, 0.266349274812368, 1.1303082088614003, 0, 1000, 5, 6, 20, 0]
  - [11, 10, 0.3495746194811031, 1.3408221792880632, 0, 1100, 4, 6, 20, 0]
  - [12, 10, 0.4011335464830376, 1.5741647635164877, 0, 1219, 4, 6, 20, 0]
  - [13, 10, 0.4722044429043061, 1.3880642387291386, 0, 1300, 3, 6, 20, 0]
  - [14, 10, 0.5507076809915654, 1.5655447801914397, 0, 1449, 3, 6, 20, 0]
  - [15, 10, 0.7030048548807883, 1.9605596518907198, 0, 1500, 4, 6, 20, 0]
  - [16, 10, 0.5347070202436559, 1.319495378777508, 0, 1600, 4, 6, 20, 0]
  - [17, 10, 0.40336669138885717, 1.3817270425863721, 0, 1700, 5, 6, 20, 0]
  - [18, 10, 0.7171597255569911, 1.9995282514817072, 0, 1815, 3, 6, 20.01, 0.01]
  - [19, 10, 0.5315048123346523, 1.8546347868104824, 0, 1900, 4, 6, 20, 0]
  - [20, 10, 0.35706505208210104, 1.5830412077020743, 0, 2000, 3, 6, 20, 0]
  - [21, 10, 0.38090297028329145, 1.3875038984554875, 0, 2100, 7, 6, 20, 0]
  - [22, 10, 0.36594880314763595, 1.3313138550213512, 0, 2200, 7, 6, 20, 0]
  - [23, 10, 0.6536502149767799, 1.880001671091117, 0, 2300, 5, 6, 20, 0]
  - [24, 10, 0.42534028141564073, 1.4633249761537788, 0, 2400, 5, 6, 20, 0]
  - [25, 10, 0.399970528331304, 1.3741168724464234, 0, 2500, 7, 6, 20, 0]
  - [26, 10, 0.5775801708856114, 1.7077573431146624, 0, 2600, 10, 6, 20, 0]
  - [27, 10, 0.8328675943661744, 2.1789276629034955, 0, 2743, 5, 6, 20.01, 0.01]
  - [28, 10, 0.5893472553473069, 1.9723182461041715, 0, 2800, 4, 6, 20.01, 0.01]
  - [29, 10, 0.65921232618335, 2.0300662345568536, 0, 2900, 3, 6, 20.06, 0.07]
  - [30, 10, 1.0958623306098247, 2.368671181481958, 0, 3000, 6, 6, 20.2, 0.13]
  - [31, 10, 1.1129845723534166, 2.5012707166040533, 0, 3100, 8, 6, 20.01, 0.06]
  - [32, 10, 1.090863702629394, 2.574615137749015, 0, 3200, 7, 6, 19.96, 0]
  - [33, 10, 0.6666364557780685, 2.0748043832623915, 0, 3300, 6, 6, 20, 0]
  - [34, 10, 0.5993452169453083, 1.9165539131478924, 0, 3400, 6, 6, 20, 0]
  - [35, 10, 0.6887469175490979, 1.970374339082927, 0, 3500, 6, 6, 20, 0]
  - [36, 10, 0.9677454237075784, 2.4300833651881564, 0, 3600, 6, 6, 20.01, 0.01]
  - [37, 10, 1.3494751726015723, 2.7950534656354766, 0, 3700, 6, 6, 20, 0]
  - [38, 10, 1.376286855248058, 2.7443040095609894, 0, 3800, 4, 6, 20, 0]
  - [39, 10, 1.4087703826707545, 2.7963639236204823, 0, 3900, 6, 6, 20, 0]
  - [40, 10, 1.118153282385942, 2.3878698111557815, 0, 4000, 6, 6, 20, 0]
  - [41, 10, 0.9738782273864349, 2.4764132551851596, 0, 4100, 10, 6, 20, 0]
  - [42, 10, 1.3808197361627759, 2.8130306970961887, 0, 4200, 6, 6, 20, 0]
  - [43, 10, 1.0856723555171666, 2.5088555147579217, 0, 4300, 8, 6, 20, 0]
  - [44, 10, 1.053261839227506, 2.3371033483622066, 0, 4400, 9, 6, 20, 0]
  - [45, 10, 1.4018332295121865, 2.874393130738598, 0, 4500, 8, 6, 20, 0]
  - [46, 10, 1.0854903749012508, 2.499119648388245, 0, 4600, 11, 6, 20, 0]
  - [47, 10, 1.460011289623236, 2.8053840339750353, 0, 4700, 4, 6, 20, 0]
  - [48, 10, 1.4216739960542333, 2.76472121044471, 0, 4800, 3, 6, 20, 0]
  - [49, 10, 0.9617788903245926, 2.4114571604021213, 0, 4900, 3, 6, 20, 0]
  - [50, 10, 0.7593545212057687, 2.1160643270685107, 0, 5000, 2, 6, 20, 0]
  - [51, 10, 0.42163081950030445, 1.5515763077917628, 0, 5100, 2, 6, 20, 0]
  - [52, 10, 0.24003329491517952, 1.131306270727509, 0, 5200, 5, 6, 20, 0]
  - [53, 10, 0.4981759059130508, 1.6467895452341035, 0, 5300, 4, 6, 20, 0]
  - [54, 10, 0.418512877394318, 1.4757148563069673, 0, 5400, 5, 6, 20, 0]
  - [55, 10, 0.4405817094624331, 1.539867782667301, 0, 5500, 9, 6, 20, 0]
  - [56, 10, 0.5641535449558333, 1.8174408242170668, 0, 5600, 7, 6, 20, 0]
  - [57, 10, 0.5293712536033329, 1.8062046352024625, 0, 5700, 6, 6, 20, 0]
  - [58, 10, 0.33807362326068713, 1.4937656241659163, 0, 5800, 5, 6, 20, 0]
  - [59, 10, 0.3845837691935483, 1.3118446456689874, 0, 5900, 8, 6, 20, 0]
  - [60, 10, 0.6136685714453742, 1.9993542929168462, 0, 6000, 6, 6, 20, 0]
  - [61, 10, 0.7011038734459231, 1.8388807969214394, 0, 6100, 7, 6, 20, 0]
  - [62, 10, 0.7633990960800741, 1.829246719793704, 0, 6200, 7, 6, 20, 0]
  - [63, 10, 0.7330274030108026, 2.101581640989759, 0, 6300, 4, 6, 20, 0]
  - [64, 10, 0.8689484607082097, 1.9836653265215145, 0, 6400, 4, 6, 20, 0]
  - [65, 10, 0.949444696468107, 2.0686451697294403, 0, 6500, 6, 6, 20, 0]
  - [66, 10, 1.052382557275836, 2.1816529342632043, 0, 6600, 6, 6, 20, 0]
  - [67, 10, 1.1810680179317148, 2.560185207570798, 0, 6700, 5, 6, 20, 0]
  - [68, 10, 1.0107869894386687, 2.3490116711944067, 0, 6800, 7, 6, 20, 0]
  - [69, 10, 1.0084777678660195, 2.446823358675066, 0, 6900, 9, 6, 20, 0]
  - [70, 10, 1.7434988915064331, 3.109578379609875, 0, 7000, 6, 6, 20, 0]
  - [71, 10, 1.7352656355518044, 3.0623157841349373, 0, 7100, 7, 6, 20, 0]
  - [72, 10, 1.4817033819747072, 2.9985329158569294, 0, 7200, 5, 6, 20, 0]
  - [73, 10, 2.178299074238644, 3.5433865503834436, 0, 7300, 5, 6, 20, 0]
  - [74, 10, 1.4437124079843155, 3.1886858657846715, 0, 7400, 6, 6, 20, 0]
  - [75, 10, 1.3552678562291192, 3.0534354738770464, 0, 7500, 6, 6, 20, 0]
  - [76, 10, 1.4734879437959847, 3.1160913112320245, 0, 7600, 7, 6, 20, 0]
  - [77, 10, 1.5928269021806845, 3.3993092746802986, 0, 7700, 8, 6, 20, 0]
  - [78, 10, 1.561285044767267, 3.2214217590494947, 0, 7800, 9, 6, 20, 0]
  - [79, 10, 1.4119372662530696, 3.1213221700001927, 0, 7900, 7, 6, 20, 0]
  - [80, 10, 1.3582266263686607, 3.040181292775896, 0, 8000, 5, 6, 20, 0]
  - [81, 10, 1.7931595867787997, 3.214764185126199, 0, 8100, 5, 6, 20, 0]
  - [82, 10, 2.0408141877203745, 3.433215344850024, 0, 8200, 6, 6, 20, 0]
  - [83, 10, 1.6125143097311467, 3.116167369182852, 0, 8300, 7, 6, 20, 0]
  - [84, 10, 1.3565881106610171, 3.011553810872745, 0, 8400, 7, 6, 20, 0]
  - [85, 10, 1.5282782194888593, 3.0859167997848402, 0, 8500, 8, 6, 20, 0]
  - [86, 10, 1.870353052591718, 3.3502607709906864, 0, 8600, 9, 6, 20, 0]
  - [87, 10, 1.8049058118805856, 3.2576087283036803, 0, 8700, 8, 6, 20, 0]
  - [88, 10, 1.537034559829506, 2.9976461159319303, 0, 8800, 9, 6, 20, 0]
  - [89, 10, 1.5067769511681701, 2.789605913825557, 0, 8900, 9, 6, 20, 0]
  - [90, 10, 2.055447337978143, 3.5365382952204523, 0, 9000, 6, 6, 20, 0]
  - [91, 10, 1.4720413598006565, 3.0922197870401247, 0, 9118, 7, 6, 20, 0]
  - [92, 10, 2.3986646572156602, 3.7588914029877385, 0, 9200, 7, 6, 20, 0]
  - [93, 10, 1.9442753258644248, 3.386637050076182, 0, 9300, 7, 6, 20, 0]
  - [94, 10, 1.8965673947838362, 3.3424408177999383, 0, 9400, 7, 6, 20, 0]
  - [95, 10, 1.603239312891138, 2.9607546940975116, 0, 9500, 6, 6, 20, 0]
  - [96, 10, 1.7292617430775883, 2.9549733516199193, 0, 9600, 8, 6, 20, 0]
  - [97, 10, 1.59142347486454, 2.9879474485111306, 0, 9700, 8, 6, 20, 0]
  - [98, 10, 1.655951607687891, 3.1382854273752376, 0, 9800, 10, 6, 20, 0]
  - [99, 10, 1.655257968712266, 3.2757823943156703, 0, 9900, 9, 6, 20, 0]
# checksum fnv1a64 4a2f59b416db541f
