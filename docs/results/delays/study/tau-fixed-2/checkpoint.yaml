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

rng: 17208398821272340338 4926297959788973787 937186718909429871 11043989861085916225 1052678258232182767 13640091466080107892 10739172754977618321 12581325689355919740 4151760720258525584 17789047782565570754 11040654644492096329 319887536986991400 17569938676511888027 10676455876479111390 6128429098922385962 15390160979676710520 5761416162457606536 12897665645154003121 10840338484335242762 11000001242569998136 11404959050228401841 12084739448462205123 4713072071415038645 4431701387037802000 15737958252308864951 11319031672585500904 5645534215766441183 514186386497956313 1897479922160300868 8034562189338689770 5968988037605669698 8470787443881536505 5480067007675107609 3106850193577828915 17780287405960294033 14503124798748156142 7950591574613093602 5666329232476438448 13683588517620816389 17918331241168267607 10183927287085949206 16235217499135717259 2293507582696586077 17583598426299307942 15371690824062397021 12094615190654825917 3842807217443842861 4092911954530393756 6154992724475975868 18109146576774247276 474305133123467303 10593043630580836878 1688635382762339472 14122233718062771163 16984881042417453308 982898155220942119 9504099571595612009 12649304772691327844 17005720977566650712 13298544053436969856 5263158726047053410 7071311856040858787 824014777411177223 7100029393389012429 15624428749299267945 5006797372231896377 15690537476915770317 9191776707050228518 12223977187095088239 11765485294216764558 8119217548785736616 10526826862824704330 4414654481364153449 12815582591670882312 11484070904873473251 1140451971148164358 17200082984284441396 11428343094808375447 7547728642050831511 15885921275407606545 8764500413050566337 9129077363751867014 13951598575498540487 1365619143339671204 14539317496215111582 8473980513964847301 5045225350792893059 13934180769324382800 13839605923662379891 6153402366035477075 17896068238473141265 11699439605724160866 14551917527822189609 5376533533219631439 10784584146549369507 13589407871465454336 4360562276783051411 13551962193904136205 9495417083485447083 112665091047883437 3833750779950995107 12465993052979922566 11094312549931461080 18078316749736125957 2097202288469785592 5187522943821938751 16641816534582636582 1668689291874161179 11767587421273660726 7590817805374902447 13342179002125316968 13596491491718199108 14734296196191214897 10735067176653251709 6596501898283576661 9067014879433816987 3033283302953496353 3437855111751529664 2028400691072491878 13487995063674741209 14667805191454164560 92709492054668256 4218692795892567357 15448511635644103410 6529795063576098836 5840269552925650109 1638299317882189418 645539923604942118 10141897550544781699 10937725536923340853 12448559437132149595 5783981104899463320 16998545962767401719 4777785972428399594 5263616735878523021 16018477342607662460 5829838932257806447 12388985264353635647 9217305236047242007 14494326292534199221 3367122465169109289 6725123209275987358 3307245238273964942 6880999559973502349 5042320083730437804 9330155603417548369 651110457477578667 11682857701750309830 14506713479138435044 2258169984358827967 11510493366329587584 10268094269336061370 1225630939585914264 3826657905517482299 3908977479596342705 18086441316092595662 5008308988591970922 10694704757188982089 15729170175745353609 15607053441422449394 396768152425349010 11800099429457668211 10376600858392638119 3446364897197227904 17686478470834444146 8330836487549248264 11828675213874446875 14724019341939308623 6474677779007324759 4240066391100037154 11747425749116574598 4014756359982299914 10149480748297161005 8639842119422275722 4826067220110285359 9869679992475402189 7676873540775441091 8934263750677917295 10516985413492032298 1777487973420315051 3465330431011322164 5088121928996313846 5676814746386729162 3908765589600117167 4671670800887689589 7805242485446914113 15344991170181415612 13958132676449346532 12047699650384166304 4350380345710639170 17212802041495706434 10159547303552626531 15391461060466453306 13906197109081184390 99815964039422404 12847246082323697891 2919188778637958541 17920196534976142546 7843567643078451788 2209045610204078220 763218186955875137 12372426395050031161 4998010202522549773 11730961040080603801 8995123401272249261 14521660530771203106 576663009596444818 7311687750957536045 17841692025462265776 1862785636403416023 11117273756482814352 7257636433244384420 13095231726698790068 17934178406956279034 9665154616875108893 6623898918299391649 5332180851952128251 336016516771398783 16562812023353147067 3927793390116452518 67337890076055955 3338573468859363275 7201974440461577725 7655951539099961094 10733169233327157100 15172250926465068494 1928581502056717428 9637895912060037258 12836395933796640588 17660014485560458904 42178646267964888 15192973713741378648 13655508274041336243 17653765220113866282 7469907955256930673 5229966445609909684 17608854444829453768 13688981789201683056 17968085813634862695 5086119905180380069 3948315805226388512 3592805351787282562 9961879997498340126 7461413090681612493 18158392649756238845 14080384647954695464 16388882726459023513 14170149263927887102 611507531723394349 10624994616180279728 9160669231523664679 12990548867422260557 5457122482886804944 3646034336905984290 2335207114872621209 464375005665977303 6944369412355855078 18215531271243125725 12901057915428327214 737740282601742916 17446318832572241763 7351279755095945135 14769589529679384934 8077603371927583602 4035176367823028660 13292019842326656478 1761981695845038165 8753439756713594201 14294105282712986707 11431603688116758422 974363458921354631 3433879571836402988 1013637579139599103 5180729415910956978 17722264421207803342 8763971480522015006 7753422367111898617 15588631696655248115 15315540592165580623 12895163708087583249 7316177948155673027 7506789224550593354 14559119586330058014 3672330001498259073 8692007438016654460 2355579860450230128 12731540547695367832 15366596898850520820 14413070410864609289 16501493557105114120 6409974701411796928 12014252295454414960 5747488487453667165 17111975397347787367 7386363865293004616 18206056641090502515 1670950348725756861 7217181971077201619 7926842728143137408 16160949414491603143 16934969772341047839 15057867660881802134 13370802094028154903 2194136277448091641 6151691008791104393 1165006543086398811 5367187270010779068 12692063244922751681 11094143228008306059 4423609716017310383 605590269147757354 13505264427774897783 217
next_genome_id: 10100
next_species_id: 195
threshold: 6
innovations:
  next_node: 15
  next_innovation: 32
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 10, 22], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 14, 30], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 9, 20], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 11, 24], [4, 12, 26], [4, 13, 28], [9, 8, 21], [10, 5, 23], [11, 7, 25], [12, 8, 27], [13, 5, 29], [14, 5, 31]]
  splits: [[0, 5, 10], [2, 5, 14], [3, 8, 9], [4, 5, 13], [4, 7, 11], [4, 8, 12]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0757424632862642, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.605341646963953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.363832591257023, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6400831616413343, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4941470730229078, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.24559364945367745, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.33786943672138947, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.18812279312046915, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.22145815977460814, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1379935674230754, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.859839240786994, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.1705929135544415, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.26475394894773835, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.794792746895466, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4005822879770431, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7576909510811696, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.9947525491839264, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6871383941352736, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.096203466331077, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2130931786405466, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1768526090818049, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.605341646963953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.363832591257023, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6400831616413343, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4941470730229078, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08125916575191983, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.33786943672138947, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.18812279312046915, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.22145815977460814, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1379935674230754, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8739105484938825, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7573464812100037, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.594063497761584, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.794792746895466, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5410081945126333, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8966575565861685, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.9947525491839264, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5250519151354065, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.096203466331077, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2130931786405466, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1768526090818049, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.6534777828160143, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.363832591257023, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.5848892174571834, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4941470730229078, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08125916575191983, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.33786943672138947, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.18812279312046915, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.22145815977460814, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1379935674230754, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.859839240786994, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7573464812100037, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4134328045495673, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.794792746895466, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5410081945126333, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7576909510811696, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.9947525491839264, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6871383941352736, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.096203466331077, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1019725133361642, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1768526090818049, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.5967840771514217, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.751662972594052, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2901545125585225, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4941470730229078, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7249113459221418, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.33786943672138947, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.18812279312046915, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1572759687236547, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1379935674230754, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8591505791989364, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7573464812100037, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.26475394894773835, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.794792746895466, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5410081945126333, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7576909510811696, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.9947525491839264, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6871383941352736, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.096203466331077, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2130931786405466, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1768526090818049, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.605341646963953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.363832591257023, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6400831616413343, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4941470730229078, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10590625036648374, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.06911271861017387, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1473494694709665, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.46734813805580055, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1379935674230754, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.859839240786994, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7573464812100037, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.26475394894773835, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.794792746895466, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5410081945126333, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.6954802225348262, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.9947525491839264, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6871383941352736, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.096203466331077, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8511624184202486, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1768526090818049, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.605341646963953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.363832591257023, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6400831616413343, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4941470730229078, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08125916575191983, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.33786943672138947, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.18812279312046915, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.22145815977460814, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1379935674230754, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7455848299147092, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.33233136019453513, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.26475394894773835, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.794792746895466, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5410081945126333, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.1373684893648073, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.8886478027400964, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6871383941352736, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.096203466331077, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2130931786405466, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6440468967431244, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.605341646963953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.363832591257023, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6400831616413343, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4941470730229078, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08125916575191983, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.33786943672138947, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.18812279312046915, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.657990860286148, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1379935674230754, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.12626945779871301, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7573464812100037, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.0410335681384047, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.1146414476837068, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5410081945126333, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7576909510811696, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.1606574913248067, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6871383941352736, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.096203466331077, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9120312581190619, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1768526090818049, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.955448760889449, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.363832591257023, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6400831616413343, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4941470730229078, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08125916575191983, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7713595997260045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.43428267215867133, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2989621966843796, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.3498803229976764, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.859839240786994, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7573464812100037, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.27818930962161814, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.372836708698648, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5410081945126333, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7576909510811696, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.9947525491839264, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6871383941352736, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.096203466331077, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2130931786405466, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2174076410274739, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.825350733919836, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.643753345205879, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.820036549338194, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6791441093954214, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08125916575191983, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.33786943672138947, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2958848056861415, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3542396036526976, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1379935674230754, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.859839240786994, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7573464812100037, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.26475394894773835, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.794792746895466, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5410081945126333, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7576909510811696, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.9947525491839264, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6871383941352736, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.096203466331077, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2909353960152907, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1768526090818049, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.9398693366436133, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.363832591257023, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6400831616413343, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9773436421101636, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08125916575191983, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25876852056673216, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.18812279312046915, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.22145815977460814, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1379935674230754, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7480806031444936, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7573464812100037, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.26475394894773835, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.42556377980623, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5410081945126333, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7576909510811696, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.9947525491839264, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0579601719014846, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.096203466331077, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2130931786405466, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1768526090818049, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.605341646963953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.363832591257023, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4671092692031815, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.445843521876819, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08125916575191983, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.33786943672138947, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.18812279312046915, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.10419975936145558, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.46801096859558466, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.859839240786994, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6117121064839806, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.26475394894773835, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.794792746895466, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5410081945126333, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7576909510811696, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.9947525491839264, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0498865952688594, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.096203466331077, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.599912734483553, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1768526090818049, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.605341646963953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.363832591257023, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6887245218387283, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4941470730229078, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08125916575191983, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.33786943672138947, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.18812279312046915, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.22145815977460814, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1379935674230754, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.859839240786994, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7573464812100037, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.26475394894773835, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.794792746895466, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5410081945126333, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7576909510811696, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.9947525491839264, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6871383941352736, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.096203466331077, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2130931786405466, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1768526090818049, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.605341646963953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.710868165992908, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6400831616413343, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1464314849727075, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08125916575191983, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.33786943672138947, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6758879890215652, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.22145815977460814, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1379935674230754, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.859839240786994, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7573464812100037, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.26475394894773835, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.794792746895466, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5410081945126333, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5893857042852408, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.2905329011404514, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6871383941352736, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.096203466331077, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2130931786405466, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4145438584123885, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.024495173584072, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.363832591257023, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6400831616413343, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4297551267432713, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08125916575191983, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.33786943672138947, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.18812279312046915, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.22145815977460814, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1379935674230754, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.859839240786994, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7573464812100037, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.26475394894773835, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.794792746895466, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5410081945126333, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5664915141444837, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.5937412605233536, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6871383941352736, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.096203466331077, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2130931786405466, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6146802090156376, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6915276114797344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.363832591257023, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6400831616413343, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1943281762783349, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08125916575191983, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.33786943672138947, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.18812279312046915, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.22145815977460814, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1379935674230754, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.549494444972437, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7573464812100037, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.26475394894773835, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.794792746895466, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5410081945126333, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7576909510811696, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.039343258114923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6871383941352736, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.096203466331077, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2130931786405466, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.334147666199638, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.605341646963953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.1934694549760154, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6400831616413343, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4784902398935313, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9444764903037488, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.33786943672138947, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.18812279312046915, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.32160108519265673, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1379935674230754, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.859839240786994, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7573464812100037, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.26475394894773835, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.794792746895466, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5410081945126333, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7576909510811696, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.9947525491839264, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6871383941352736, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.096203466331077, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6338562831811054, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1768526090818049, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.605341646963953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.363832591257023, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6400831616413343, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5993461244997524, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08125916575191983, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.33786943672138947, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5751812595071568, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.22145815977460814, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.259510692371967, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.859839240786994, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7573464812100037, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.26475394894773835, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.794792746895466, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5410081945126333, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7576909510811696, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.5484570438945795, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6871383941352736, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.6248942105171404, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9824094901240321, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07412528795664675, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.605341646963953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.363832591257023, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.4528354614347405, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4941470730229078, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4243792964983574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.33786943672138947, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.18812279312046915, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3765930493705276, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7239644163756476, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.859839240786994, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.614068263140212, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.10217294155095147, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.196990186151234, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9625530770836769, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7576909510811696, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.9947525491839264, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6871383941352736, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.096203466331077, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2130931786405466, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1768526090818049, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.605341646963953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.363832591257023, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.661861717934067, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4941470730229078, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08125916575191983, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.33786943672138947, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6789656558705324, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.22145815977460814, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1379935674230754, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.859839240786994, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7573464812100037, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.26475394894773835, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.794792746895466, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4241785589703198, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.168479802049555, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.9947525491839264, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6871383941352736, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.617366265821482, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2130931786405466, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1768526090818049, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.605341646963953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.363832591257023, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6400831616413343, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4941470730229078, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08125916575191983, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.33786943672138947, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07384263238047861, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.22145815977460814, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7885866196239064, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.859839240786994, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7573464812100037, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.915248815477842, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.794792746895466, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5410081945126333, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7576909510811696, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.647056444703622, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8269521322854713, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.096203466331077, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9742117796073655, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1688466262656225, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.605341646963953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.363832591257023, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6400831616413343, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4941470730229078, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08125916575191983, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.33786943672138947, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.18812279312046915, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.22145815977460814, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1379935674230754, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.859839240786994, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5262309807761979, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.26475394894773835, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.794792746895466, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5410081945126333, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7576909510811696, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.9947525491839264, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6871383941352736, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.096203466331077, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2130931786405466, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5824202582145789, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.605341646963953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.363832591257023, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6400831616413343, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4941470730229078, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08125916575191983, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.33786943672138947, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.18812279312046915, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.22145815977460814, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1379935674230754, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.46334119760167214, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7573464812100037, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.26475394894773835, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.794792746895466, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7079673771645938, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7576909510811696, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.9947525491839264, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6871383941352736, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.096203466331077, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2130931786405466, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1768526090818049, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.553588622651059, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7882695241430357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6400831616413343, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4941470730229078, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08125916575191983, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.33786943672138947, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21963653774348563, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.22145815977460814, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1379935674230754, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.859839240786994, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7573464812100037, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.26475394894773835, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.794792746895466, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.31585714177224655, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7576909510811696, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.9947525491839264, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6769611846882281, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.588644039828556, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2130931786405466, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1768526090818049, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.605341646963953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.363832591257023, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6400831616413343, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0761538858753734, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08125916575191983, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.33786943672138947, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.18812279312046915, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.22145815977460814, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1379935674230754, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7572864324719798, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7573464812100037, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.07442782141597659, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.794792746895466, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5410081945126333, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8917533388967653, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.9947525491839264, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6871383941352736, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.096203466331077, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2130931786405466, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1768526090818049, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.605341646963953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.41793513154972, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6400831616413343, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4941470730229078, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08125916575191983, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.33786943672138947, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.26061752483505884, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.22145815977460814, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.015998440135347, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.859839240786994, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7573464812100037, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.26475394894773835, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.794792746895466, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5806661556267164, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7576909510811696, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.9947525491839264, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6871383941352736, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.9708389929563834, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2130931786405466, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.733630758219039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.028419866516185, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.439746935606486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2288931269005436, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2898353399862796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5457808401911337, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5382665019369659, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7115654172085244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2058680284405994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4531001885483394, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3557723205187542, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.1094539321527064, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15895107331530967, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.35547212701583, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.616629943375051, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5721198490205959, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1347719750208822, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2057293663869793, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0283409518974624, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8783501584319798, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.733630758219039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.410772591449569, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.439746935606486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2288931269005436, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6668346487741152, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5457808401911337, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5382665019369659, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1151153502505022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2058680284405994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4531001885483394, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6521798246624622, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.1094539321527064, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15895107331530967, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.35547212701583, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.616629943375051, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5721198490205959, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.701714608485438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.653207427500214, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0283409518974624, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8783501584319798, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.733630758219039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.6628025502213197, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5506101475771965, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2288931269005436, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.165818830510579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2771443241301985, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5382665019369659, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1151153502505022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2058680284405994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1007295715609424, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.2488179840301883, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.274561152907855, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15895107331530967, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.35547212701583, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.616629943375051, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0872357253237284, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.701714608485438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.370882672142931, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5778156066084401, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1515394006514357, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.733630758219039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.170212730268973, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.2704057871713177, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2288931269005436, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2898353399862796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9174129806501856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7195865456723864, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.283106955483458, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2058680284405994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3556612779323887, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3557723205187542, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8892176006214232, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3305429975714089, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.35547212701583, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7190197961482723, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5721198490205959, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2824717881763106, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2057293663869793, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5778156066084401, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1515394006514357, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4082236857125008, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.577157415174235, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.439746935606486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.803409776264498, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2898353399862796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9174129806501856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5382665019369659, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2697611870734566, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2058680284405994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4531001885483394, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3557723205187542, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.20726516523509, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.26327364835519584, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.35547212701583, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6408769785460353, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4890570500183088, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.701714608485438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2615731538767507, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5778156066084401, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.46531483633581505, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9533667859259096, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.170212730268973, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.439746935606486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2288931269005436, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2898353399862796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1657734913011482, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0499102941128626, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.283106955483458, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2058680284405994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.224397987192427, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.393437750475531, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.3728709892408006, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15895107331530967, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.35547212701583, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.1675512861860837, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9059997754652475, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3853583868965211, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7766614727973071, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5778156066084401, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9883262379000801, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9533667859259096, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.170212730268973, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.439746935606486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2288931269005436, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2923699852889516, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3599256558305552, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9418154074334173, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1151153502505022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.628327563120582, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.224397987192427, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.9315798115615601, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.094107631928123, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15895107331530967, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.8738585411725874, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.1675512861860837, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5721198490205959, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.701714608485438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6466770303135825, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5778156066084401, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.077250050049513, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.733630758219039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.2662651182230613, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.903430972670537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2288931269005436, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.543301482300253, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9174129806501856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6947049899711433, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1151153502505022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2058680284405994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8706250154163633, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3557723205187542, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.274561152907855, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15895107331530967, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.281990069795939, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.304244113749729, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5721198490205959, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.701714608485438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2057293663869793, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6383126042515714, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1515394006514357, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9584215719982145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.170212730268973, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.439746935606486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3546767692851063, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.257923077317864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.993395692027883, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5382665019369659, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7570991053260563, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2058680284405994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.96649789176975, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3557723205187542, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4430848728916583, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15895107331530967, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.025947615329527, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.616629943375051, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5721198490205959, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.701714608485438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2057293663869793, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0283409518974624, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8783501584319798, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.733630758219039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.6134931236303363, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5506101475771965, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2288931269005436, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2898353399862796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9174129806501856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5382665019369659, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8035162051835667, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3732922730752555, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9494022515663808, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3557723205187542, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.274561152907855, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15895107331530967, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.35547212701583, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.2486386664073077, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2633375366097392, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.701714608485438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2057293663869793, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5778156066084401, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.095157528546528, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.41015092199500336, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1577923264208891, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9029466227127032, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8095902742009308, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2567113466488338, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7754326904658786, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5265474674554558, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.870493563501655, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.34128530110827815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.3337694927302604, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4226960060693041, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.7831311240110757, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7847117166278459, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.0718527721738025, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5410081945126333, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.926587129078687, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.579805134578727, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46156146854026847, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 5.238870078454111, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.30496349692723, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.41015092199500336, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4784227825029468, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2699482006585248, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2985065754648357, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2567113466488338, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7754326904658786, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5265474674554558, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.870493563501655, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17772684218197088, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.239052917640461, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4226960060693041, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.7831311240110757, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7847117166278459, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.9315057722509676, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5410081945126333, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.3754277109596487, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.579805134578727, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.08381962842355861, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 4.66939926790054, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.066575116580729, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.41015092199500336, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5642433561970859, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9029466227127032, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2985065754648357, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6495025887861006, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7754326904658786, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5265474674554558, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.870493563501655, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17772684218197088, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.9574918331684437, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.994177157854253, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.6808073163872104, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7847117166278459, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.0718527721738025, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5410081945126333, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.926587129078687, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.579805134578727, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.09770797078267535, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 4.66939926790054, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.7704119120008666, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24346241315181053, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.23735165334346, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0373387058897114, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2985065754648357, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2567113466488338, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7754326904658786, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7291009424723632, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.870493563501655, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17772684218197088, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.561282138691296, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4226960060693041, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.7831311240110757, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7847117166278459, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.0718527721738025, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5410081945126333, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8304759238248103, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.4356345474270324, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9619426539962846, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 4.1977392924904136, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.30496349692723, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6567378853494683, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5642433561970859, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9029466227127032, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2985065754648357, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2567113466488338, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6801448507460806, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5265474674554558, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5276438069606777, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17772684218197088, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.9574918331684437, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4226960060693041, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.7831311240110757, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7847117166278459, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.0718527721738025, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3955655408666464, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.926587129078687, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.1216551813782556, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46156146854026847, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 4.66939926790054, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.30496349692723, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.41015092199500336, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5642433561970859, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0766333585637886, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3062297374112949, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.423779588882065, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2341099894109728, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5265474674554558, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.870493563501655, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.04047076896610041, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.9574918331684437, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2385412959138553, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.215512929929562, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7847117166278459, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.0718527721738025, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5410081945126333, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.926587129078687, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.579805134578727, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4854939342134868, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 4.66939926790054, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.30496349692723, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7039951811382901, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5642433561970859, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9029466227127032, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2985065754648357, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2567113466488338, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0712464425216912, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5265474674554558, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7926784624073784, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9162531211190112, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.9574918331684437, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1382254792441782, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.0647725113293376, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7847117166278459, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.0718527721738025, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.13448950430225148, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.581360625194667, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.336000859122533, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46156146854026847, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 4.66939926790054, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.30496349692723, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9792781444030425, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7398836621586273, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9029466227127032, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2985065754648357, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2567113466488338, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8208077832410274, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9659520736223859, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.15199788759308364, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17772684218197088, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.964509018758374, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4226960060693041, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.7831311240110757, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7847117166278459, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.0718527721738025, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5410081945126333, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4546543772228837, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.579805134578727, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46156146854026847, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 4.66939926790054, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.30496349692723, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.41015092199500336, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5642433561970859, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9029466227127032, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2985065754648357, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3786030700844083, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7754326904658786, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.238510376466961, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.13869526285921, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17772684218197088, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.049572470094434, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.511051138835615, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.7831311240110757, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7847117166278459, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.0718527721738025, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5410081945126333, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.926587129078687, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.579805134578727, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46156146854026847, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 4.66939926790054, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.30496349692723, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.41015092199500336, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5642433561970859, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9029466227127032, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0715146582960369, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2567113466488338, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7754326904658786, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5265474674554558, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.132784299926258, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17772684218197088, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.228286839737721, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4226960060693041, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.7831311240110757, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7847117166278459, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.0718527721738025, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08780123144805596, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.926587129078687, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.579805134578727, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46156146854026847, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 5.062764932418261, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.30496349692723, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.41015092199500336, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2336533212698644, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9029466227127032, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2985065754648357, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2567113466488338, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.12501547731186247, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5265474674554558, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.870493563501655, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17772684218197088, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.9574918331684437, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4226960060693041, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.7831311240110757, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7847117166278459, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.6017783967640526, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1944708409307319, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.926587129078687, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.8721853948096667, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46156146854026847, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 4.66939926790054, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.30496349692723, enabled: true}
  - id: 10046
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
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5885789098558403, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.453248076953855, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.736577627806375, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.294121924547801, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3832614348927885, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9093558832910258, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4769147694227193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.696121206367212, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9700167980975265, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5435054579966425, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0795704372858639, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6651146128143623, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5849479249380899, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.698456551160032, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7121712637541615, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.4496115479656626, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.6654438080330514, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.16569363018803357, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5735558507154644, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.815806199926564, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5885789098558403, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.453248076953855, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.736577627806375, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.294121924547801, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3832614348927885, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9093558832910258, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4769147694227193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.696121206367212, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9700167980975265, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9845332538597553, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0795704372858639, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6651146128143623, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5849479249380899, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.698456551160032, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7121712637541615, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.4496115479656626, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.277633462566966, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.16569363018803357, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5735558507154644, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.815806199926564, enabled: true}
  - id: 10048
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
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5885789098558403, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.961315006213731, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.734251575841391, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.7110129991184873, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3832614348927885, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9093558832910258, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4769147694227193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.56735473677427, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.70513349915279, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5435054579966425, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.142135082783921, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.1314389804650475, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05973247700186818, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.152496445823109, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0642546551693566, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.4496115479656626, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.6654438080330514, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6365737696744534, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5735558507154644, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.815806199926564, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5885789098558403, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.668543897833179, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.736577627806375, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.533957244760266, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3832614348927885, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9093558832910258, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4769147694227193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.32100790386316, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9700167980975265, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5435054579966425, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6627473234084744, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6651146128143623, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5849479249380899, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.698456551160032, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7121712637541615, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.4496115479656626, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.6654438080330514, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.16569363018803357, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5735558507154644, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.815806199926564, enabled: true}
  - id: 10050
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
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7602680782740913, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.961315006213731, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.736577627806375, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6304909359683759, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.833868607284678, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9093558832910258, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8309299542637826, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9644639457060886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2432333888228952, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.420916471441014, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.142135082783921, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6651146128143623, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5849479249380899, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.364075153709905, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5566053857241076, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.014148508497766, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.916619010273578, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5866854089814934, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5735558507154644, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.815806199926564, enabled: true}
  - id: 10051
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
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5885789098558403, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.453248076953855, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.736577627806375, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.294121924547801, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3832614348927885, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9093558832910258, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4769147694227193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2304520863104607, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9700167980975265, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.038897148041516, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6358078466464374, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8381698301196336, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5849479249380899, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.698456551160032, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.721962109737779, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.613554917727817, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.3223501995058853, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.16569363018803357, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5735558507154644, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.815806199926564, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5885789098558403, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.453248076953855, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.736577627806375, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.294121924547801, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3832614348927885, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9093558832910258, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4769147694227193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.696121206367212, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4475021828350991, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5435054579966425, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0795704372858639, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8268563897322405, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5849479249380899, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.7290114668784717, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7121712637541615, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.4496115479656626, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.6654438080330514, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.16569363018803357, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3362150793867431, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.815806199926564, enabled: true}
  - id: 10053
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
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7968203670654566, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.453248076953855, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.869378042569577, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.466398185724958, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3832614348927885, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9093558832910258, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3442774423692917, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.696121206367212, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9700167980975265, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5435054579966425, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0795704372858639, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6651146128143623, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5849479249380899, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.698456551160032, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7121712637541615, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.4496115479656626, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.962864975857623, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.214778950774839, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3891545598191048, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.815806199926564, enabled: true}
  - id: 10054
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
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1349648086287694, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.703992987821055, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.5709917631743195, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.294121924547801, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3832614348927885, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9093558832910258, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.14652808503589054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.696121206367212, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9700167980975265, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5435054579966425, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0795704372858639, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.23755935484787, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8785722666744571, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.1593208246441877, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7121712637541615, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.4496115479656626, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.6654438080330514, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.16569363018803357, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6020546214604239, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.815806199926564, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5885789098558403, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.961315006213731, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.736577627806375, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6304909359683759, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3832614348927885, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9093558832910258, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4769147694227193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7921989828202674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2432333888228952, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.028536176023312, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0795704372858639, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6651146128143623, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5849479249380899, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.601781098209562, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7121712637541615, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.4496115479656626, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.916619010273578, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.39264428087612446, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.44242680184960065, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.815806199926564, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7602680782740913, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.961315006213731, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7273269467029118, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6304909359683759, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.833868607284678, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9093558832910258, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4769147694227193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.56735473677427, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2659905732830077, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5435054579966425, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.142135082783921, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3679690973751981, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05973247700186818, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.698456551160032, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8361538719674089, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.1144204336490797, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.916619010273578, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5830030922067069, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2681200893062651, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.0851970769938695, enabled: true}
  - id: 10057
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
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5885789098558403, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.907371847223603, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.736577627806375, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.294121924547801, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3832614348927885, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.913594790520535, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8859106048272135, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.696121206367212, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9700167980975265, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.27059164126687163, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0795704372858639, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6651146128143623, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5849479249380899, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.698456551160032, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7121712637541615, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.4496115479656626, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.7080122824734816, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9518737943706084, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5735558507154644, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.815806199926564, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.733630758219039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.321906094430328, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4660951393199615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6837446341105546, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6137867389512839, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8219997326288608, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08886951236727297, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16243909500321174, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7322846926748161, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.665085691582664, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.03331347292894238, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.6418667167470464, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6123615311459694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.9168910686181317, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.8937582846195913, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.180234968872323, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7146700634982723, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7730839635471214, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.086280302707981, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8520383646912608, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.733630758219039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.9529958739374855, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3605703830336298, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6487049370817077, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6137867389512839, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5384302793473799, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5263080410885806, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8337963004274433, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.41941997834442774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9131473125792327, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.06989838942585153, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.3557653558846834, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.39281279324928464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.2283789791811595, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.8937582846195913, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1653985372374056, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9664753319301291, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.665862566398821, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.7556269980966968, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.78663545132754, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4029943739672914, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.9529958739374855, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4660951393199615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6487049370817077, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6137867389512839, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5384302793473799, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5263080410885806, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3896053821740534, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.41941997834442774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9131473125792327, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.06989838942585153, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.60217243684707, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2895169347057161, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.2283789791811595, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.8937582846195913, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1653985372374056, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9664753319301291, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.302927624790878, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.9384757290580423, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.78663545132754, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.733630758219039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.321906094430328, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5066646698655535, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.824485395864786, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8739895667805586, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8219997326288608, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08886951236727297, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.06681505016893949, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7322846926748161, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.665085691582664, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.03331347292894238, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.6418667167470464, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5163823983457156, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4406651193299078, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.8937582846195913, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.180234968872323, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7146700634982723, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4861602204078841, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.086280302707981, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8520383646912608, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.733630758219039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.321906094430328, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4660951393199615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6837446341105546, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6137867389512839, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5384302793473799, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.23168735229911125, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3896053821740534, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.075609338768502, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.665085691582664, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.06989838942585153, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.60217243684707, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6123615311459694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.559498725410146, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.8937582846195913, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9688704922985195, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9538552435031216, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.302927624790878, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2193244293579513, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.78663545132754, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.733630758219039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.321906094430328, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4660951393199615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6837446341105546, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6137867389512839, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9567822073670073, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08886951236727297, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06072733656359343, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5760075225690018, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.665085691582664, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.03331347292894238, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.6418667167470464, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6123615311459694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.9168910686181317, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.8937582846195913, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.11188549013747484, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7146700634982723, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7730839635471214, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.086280302707981, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8520383646912608, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24966298653569075, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.321906094430328, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3504967705746806, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9370547848997557, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5930150311401998, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.00968034365305459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08886951236727297, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16243909500321174, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4015050720280158, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.665085691582664, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.44609312479089963, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.943276691802637, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9057899203867446, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.9168910686181317, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.8937582846195913, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4089731090558855, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.318767313982328, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7730839635471214, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.086280302707981, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.792926729747086, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.733630758219039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.321906094430328, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4660951393199615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6232070601442996, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6137867389512839, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8219997326288608, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08886951236727297, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16243909500321174, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7322846926748161, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.665085691582664, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.03331347292894238, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.6418667167470464, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6123615311459694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.9168910686181317, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.8937582846195913, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.180234968872323, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7146700634982723, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7730839635471214, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.6495469039548727, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8520383646912608, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.733630758219039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.9529958739374855, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4660951393199615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.87257203709476, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6137867389512839, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5384302793473799, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5263080410885806, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9309968359379531, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21681825041114444, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9131473125792327, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.06989838942585153, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.14434042269805603, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.39281279324928464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.2283789791811595, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.8937582846195913, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.18445557227971693, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8184195915505987, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.4649911811786267, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.0747096045394606, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.78663545132754, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8442497802868479, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.9529958739374855, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4660951393199615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.3268618267107284, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6137867389512839, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5384302793473799, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5263080410885806, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5247858298416626, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6589134502365743, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9742808472742455, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.07251537359880986, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5616216220954446, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.43174789629260335, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.2283789791811595, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.8937582846195913, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1653985372374056, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.4504790427159304, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.302927624790878, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.9384757290580423, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.182591411020494, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.733630758219039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.789567681331274, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.86850309926015, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6837446341105546, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6137867389512839, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5384302793473799, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.21016559790572067, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3896053821740534, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.41941997834442774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7590635758078546, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.03331347292894238, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.6418667167470464, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4631036271500837, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.9168910686181317, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6261892334339274, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.180234968872323, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9835949181373105, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.302927624790878, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.9384757290580423, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6605490953827671, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.733630758219039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.321906094430328, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3571066946288624, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6837446341105546, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6137867389512839, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8219997326288608, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08886951236727297, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16243909500321174, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7322846926748161, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.665085691582664, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.03331347292894238, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8772594041048656, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6123615311459694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.9168910686181317, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.8937582846195913, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.180234968872323, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7146700634982723, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7730839635471214, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.086280302707981, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8520383646912608, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.733630758219039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.321906094430328, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.11417005327836, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6837446341105546, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6137867389512839, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4272349247900924, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08886951236727297, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8202463992723062, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7322846926748161, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.665085691582664, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.03331347292894238, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.6418667167470464, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1251905286452732, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.8598409318319904, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.8937582846195913, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.180234968872323, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7146700634982723, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7730839635471214, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.086280302707981, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8520383646912608, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0631013771252675, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.9529958739374855, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4660951393199615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6837446341105546, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8554061152525738, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4535214187823276, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.24703408069360422, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16243909500321174, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7322846926748161, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2132085309849527, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.06989838942585153, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.6418667167470464, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2792972878178349, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.2283789791811595, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.2760654311977433, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5790754682565091, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9664753319301291, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.302927624790878, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.9384757290580423, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.78663545132754, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.733630758219039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.9529958739374855, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6735670164442933, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6837446341105546, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4785374593494474, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8219997326288608, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5263080410885806, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0209350308460516, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.41941997834442774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9131473125792327, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.03331347292894238, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.60217243684707, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.07972588640424416, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.07248362771407, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.8937582846195913, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1653985372374056, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9664753319301291, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7730839635471214, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.9384757290580423, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8520383646912608, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.733630758219039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.9529958739374855, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4660951393199615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6487049370817077, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6137867389512839, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5384302793473799, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1564724669761367, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3896053821740534, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.41941997834442774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9131473125792327, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.20093534465756685, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.60217243684707, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.39281279324928464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.2283789791811595, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.8937582846195913, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1653985372374056, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9664753319301291, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.302927624790878, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.3213975845230674, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.78663545132754, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4053266796201376, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.9529958739374855, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4660951393199615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6487049370817077, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6137867389512839, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5384302793473799, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.002811956832756035, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0458304390478332, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.41941997834442774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9131473125792327, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.06989838942585153, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.60217243684707, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.39281279324928464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.2283789791811595, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.0415255479668932, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2244265006637869, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9664753319301291, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.2498818102643265, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.9384757290580423, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.78663545132754, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.514521814835004, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.9529958739374855, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4660951393199615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6487049370817077, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.601560404816169, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37302098624771185, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5263080410885806, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3896053821740534, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.41941997834442774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.8576231443219777, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.06989838942585153, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.60217243684707, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.39281279324928464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.2283789791811595, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.8937582846195913, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1653985372374056, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9664753319301291, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.302927624790878, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.9384757290580423, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8233763672024512, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.733630758219039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.830362236993154, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4660951393199615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6837446341105546, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6137867389512839, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5384302793473799, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08886951236727297, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3896053821740534, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7322846926748161, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5470995623993582, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.17444508246143473, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.6418667167470464, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6123615311459694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.445653943173299, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.8937582846195913, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.24916527751653006, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.980671999259287, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7730839635471214, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.086280302707981, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.123626912495883, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.733630758219039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.321906094430328, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4660951393199615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6487049370817077, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6137867389512839, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8219997326288608, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08886951236727297, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3896053821740534, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04554888736508833, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9131473125792327, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.016009871957950752, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.8300345825305007, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6123615311459694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.9168910686181317, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.8937582846195913, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.180234968872323, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6769466546776155, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5400880090764779, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.086280302707981, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8520383646912608, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.733630758219039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.808444001245582, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3491767428480084, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.903345688381445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5697373086013136, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.079213717349642, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5263080410885806, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7701219627049245, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4321152598905024, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9131473125792327, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.03331347292894238, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.60217243684707, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6123615311459694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.2283789791811595, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.8937582846195913, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.083154552955175, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.154512297787772, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0165877111438517, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.086280302707981, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3548765063064228, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1809290041941654, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.9012382877133156, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4660951393199615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6487049370817077, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6137867389512839, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5384302793473799, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08886951236727297, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16243909500321174, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8350614377100952, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3275966695444819, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.03331347292894238, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.60217243684707, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.39281279324928464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.1103038209197225, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.8937582846195913, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.180234968872323, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9664753319301291, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7730839635471214, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.9384757290580423, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.78663545132754, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.733630758219039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.321906094430328, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4660951393199615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6837446341105546, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6137867389512839, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8219997326288608, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.062471265240596, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16243909500321174, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7322846926748161, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.665085691582664, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.03331347292894238, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.6418667167470464, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1407252803867627, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.9168910686181317, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.378071742401561, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.180234968872323, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7146700634982723, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7730839635471214, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.086280302707981, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8520383646912608, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.792381374069395, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.321906094430328, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4660951393199615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6837446341105546, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6137867389512839, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8219997326288608, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08886951236727297, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8482258493241313, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7322846926748161, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.665085691582664, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.03331347292894238, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.6418667167470464, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2951342221712662, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.9168910686181317, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.8787409248217883, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.180234968872323, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7146700634982723, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0695315050792, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.086280302707981, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8520383646912608, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.733630758219039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.9529958739374855, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4660951393199615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6487049370817077, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6137867389512839, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5384302793473799, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3380253770381914, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16243909500321174, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.41941997834442774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9131473125792327, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6738048446922437, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.6418667167470464, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.39281279324928464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.986046423962388, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.8937582846195913, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.36607409606022956, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9664753319301291, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.2637476602278843, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.086280302707981, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9417265069694842, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.733630758219039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.9529958739374855, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4660951393199615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6837446341105546, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8645215895547138, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5384302793473799, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08886951236727297, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16243909500321174, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7322846926748161, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9131473125792327, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.03331347292894238, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.60217243684707, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.39281279324928464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.2283789791811595, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.8937582846195913, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4344687826787667, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7146700634982723, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.302927624790878, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.2465438528518513, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8520383646912608, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.23161118480711, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.321906094430328, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.442993949509911, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6487049370817077, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6137867389512839, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.39691707671121684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9342499709869705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3896053821740534, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7322846926748161, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6522441091115603, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.06989838942585153, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.60217243684707, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6123615311459694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.235190564561027, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5103761423166944, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1653985372374056, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7146700634982723, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7730839635471214, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.9384757290580423, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.78663545132754, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.470576297366186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.321906094430328, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4660951393199615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1654306274514052, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6137867389512839, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8219997326288608, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08886951236727297, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16243909500321174, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7322846926748161, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.665085691582664, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.03331347292894238, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.6418667167470464, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.434432610825313, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.9168910686181317, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.8937582846195913, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.180234968872323, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7146700634982723, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7730839635471214, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.086280302707981, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8520383646912608, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.733630758219039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.281438691140388, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4660951393199615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6837446341105546, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6137867389512839, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5384302793473799, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.201666844594202, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16243909500321174, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7322846926748161, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.665085691582664, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.03331347292894238, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.39119685109953, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.39281279324928464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.2283789791811595, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.772996076262397, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.180234968872323, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9664753319301291, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.302927624790878, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.1063782176525354, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8520383646912608, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.261457526094167, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.277235930007169, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.188994148066008, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5226409938989172, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8000739492446058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.94707219854381, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.108248335438413, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2229206193981589, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4199835768545142, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1379935674230754, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3318451870908325, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3692497344153516, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.26475394894773835, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.3453835932908325, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5393604742375384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8966528056623317, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5331832898515019, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.36221078231655324, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.804017470941081, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.30177165770259706, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.18163385634013768, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.267918608622162, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3450816263064747, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.07150956900638095, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8000739492446058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5636796831596128, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.027877992268823, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2229206193981589, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4199835768545142, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1379935674230754, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7770932537415114, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3692497344153516, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7228818951340503, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.123533410189745, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0894294963687479, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.98980225806454, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.541961547183369, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.36221078231655324, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.804017470941081, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.005500392278530067, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1768526090818049, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.8274066012751735, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.363103298507794, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8874815869746703, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8000739492446058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09092725424856662, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.2780959806262473, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2229206193981589, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4199835768545142, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5154388645773571, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3318451870908325, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3692497344153516, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.26475394894773835, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.3453835932908325, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6956821566882538, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7653659576849345, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.671350707455136, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.36221078231655324, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.9530205754408865, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.30177165770259706, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3542298598187119, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.277235930007169, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8430265290776588, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5226409938989172, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2578989251562804, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6699132744230372, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.913671062468983, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6745784167872109, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4199835768545142, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4080859227920217, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3318451870908325, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3692497344153516, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.26475394894773835, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.993992209155368, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5393604742375384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8966528056623317, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5331832898515019, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.046322908188042466, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.804017470941081, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.30177165770259706, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1768526090818049, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.1223524706282255, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.275403172786771, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5226409938989172, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.25545672426708266, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.94707219854381, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2003254560484136, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2229206193981589, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4898885262499264, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.702471506468547, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3318451870908325, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0716665239844332, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.26475394894773835, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8369406289282837, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5393604742375384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7653659576849345, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.9204952030844833, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.36221078231655324, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6357578705954425, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.41776995887503654, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.261457526094167, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -6.079709380941475, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.425999739415101, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3376659349742671, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8000739492446058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.94707219854381, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.108248335438413, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2229206193981589, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4199835768545142, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1379935674230754, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6954577063951863, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8782546775219298, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.26475394894773835, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.3453835932908325, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5393604742375384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.164577863824386, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5331832898515019, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.09861477234342148, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 5.118773962765459, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.30177165770259706, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.18163385634013768, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.277235930007169, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.968176529300072, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3367161568492395, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8000739492446058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.94707219854381, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.108248335438413, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.72419730807137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4199835768545142, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1379935674230754, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7770932537415114, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3692497344153516, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.26475394894773835, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.3453835932908325, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0894294963687479, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5899843739781354, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.541961547183369, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.542063595528198, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.533108526910564, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.09505407243515662, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3589682667947476, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.277235930007169, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.188994148066008, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5226409938989172, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6121917788012718, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.94707219854381, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.108248335438413, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2229206193981589, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4199835768545142, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.656440470588378, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3318451870908325, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4122535287331826, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.26475394894773835, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.0014081454898816, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5269442156659776, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8954043393198714, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.541961547183369, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.36221078231655324, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.804017470941081, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4736387855189452, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1768526090818049, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.277235930007169, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.275403172786771, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2602992797974911, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7026159308000164, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2798805736942382, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.2780959806262473, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.13919497971326436, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5774652277407935, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5880493955656545, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3318451870908325, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3692497344153516, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.26475394894773835, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.3453835932908325, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5393604742375384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9681720584938696, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.671350707455136, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3441673765471137, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.9530205754408865, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.30177165770259706, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1768526090818049, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.277235930007169, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.39036883428900393, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3367161568492395, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8000739492446058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.94707219854381, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8397612185936756, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4654006638337934, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4199835768545142, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5880493955656545, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3537875630755851, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3692497344153516, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.26475394894773835, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.3453835932908325, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5393604742375384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7653659576849345, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.046325230503105, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.36221078231655324, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.804017470941081, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.30177165770259706, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.485728206933173, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -6.079709380941475, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4526849136258027, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3367161568492395, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8026287225922818, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9150987388566064, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0612869205031648, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2229206193981589, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2404056685038884, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.702471506468547, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6954577063951863, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3692497344153516, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.26475394894773835, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.3453835932908325, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5393604742375384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7653659576849345, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.9204952030844833, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0825654908319269, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.804017470941081, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.30177165770259706, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.261457526094167, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -6.079709380941475, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.188994148066008, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5226409938989172, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8026287225922818, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5581961054344226, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.108248335438413, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2229206193981589, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2404056685038884, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.6071720027002976, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3318451870908325, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8110131932516533, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.141826457515425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.3453835932908325, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5393604742375384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.08042264663724108, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5331832898515019, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.36221078231655324, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.804017470941081, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.27340844372188344, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3101123590388623, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.277235930007169, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3450816263064747, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3367161568492395, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8000739492446058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.94707219854381, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.094332372025689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9631195328586831, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4199835768545142, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1379935674230754, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2628541249792288, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.4439831253229087, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.26475394894773835, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.7035317411446758, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0894294963687479, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7008277581056443, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.541961547183369, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.36221078231655324, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.804017470941081, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.09505407243515662, enabled: true}
species:
  - id: 93
    best_fitness: 10
    last_improved: 64
    created: 58
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10067, 10079]
    representative:
      id: 9901
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.2997502029675021, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -4.716278274802524, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.9459550601365567, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.6400831616413343, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.5235883065826512, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.5073314508688249, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.33786943672138947, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.200258452284557, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.22145815977460814, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.82842918578403, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.9797264316262867, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.7573464812100037, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.26475394894773835, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.794792746895466, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.3467478029398872, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.284133834899168, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.9947525491839264, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.009094250479086852, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 2.8003158206712024, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.7646663642048592, enabled: true}
  - id: 155
    best_fitness: 10
    last_improved: 89
    created: 84
    members: [10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034]
    representative:
      id: 9932
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.733630758219039, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -4.137243311319726, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.439746935606486, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 3.2288931269005436, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.3489131695571712, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.9174129806501856, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.1590516116896175, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.1151153502505022, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.2058680284405994, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.4531001885483394, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.3557723205187542, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.274561152907855, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.37258590195098007, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -4.35547212701583, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.616629943375051, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.5721198490205959, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.24055813910092527, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.2057293663869793, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.5778156066084401, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.1515394006514357, enabled: true}
  - id: 158
    best_fitness: 10
    last_improved: 89
    created: 87
    members: [10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045]
    representative:
      id: 9955
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.41015092199500336, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.5642433561970859, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.9029466227127032, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.2985065754648357, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.2567113466488338, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.7754326904658786, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.5265474674554558, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.870493563501655, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.17772684218197088, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 3.9574918331684437, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.4226960060693041, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.7831311240110757, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.7847117166278459, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -3.0718527721738025, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.5410081945126333, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 2.926587129078687, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.579805134578727, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.46156146854026847, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 4.66939926790054, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 3.30496349692723, enabled: true}
  - id: 169
    best_fitness: 10
    last_improved: 92
    created: 91
    members: [10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057]
    representative:
      id: 9960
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
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.2294398689370688, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -4.879273052646311, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -5.295345404740612, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.6304909359683759, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.3832614348927885, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.18472897701080737, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.4769147694227193, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.2679999173429826, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.9700167980975265, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.0111247016709424, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.0563674807892647, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.55210699292922, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.5849479249380899, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.666645848447338, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.7121712637541615, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 3.076032271082927, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.916619010273578, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.4665061271092883, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.5735558507154644, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.3412703226137135, enabled: true}
  - id: 179
    best_fitness: 10
    last_improved: 97
    created: 95
    members: [10058, 10059, 10060, 10062, 10063, 10064, 10065, 10066, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10080, 10081, 10082, 10083, 10084, 10085, 10086]
    representative:
      id: 9979
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.6669370636530287, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -3.9529958739374855, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.4660951393199615, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 3.753057154151273, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.6137867389512839, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.3678416742775403, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.5263080410885806, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.3896053821740534, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.41941997834442774, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.9131473125792327, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.23181785503939917, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 3.60217243684707, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.6667718335220814, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -3.9168910686181317, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.8937582846195913, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.1653985372374056, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.1813047979107156, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -2.203968167152363, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 2.9384757290580423, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.924095052882123, enabled: true}
  - id: 182
    best_fitness: 10
    last_improved: 97
    created: 96
    members: [10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9987
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.261457526094167, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -5.277235930007169, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.188994148066008, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.5226409938989172, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.8000739492446058, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.94707219854381, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 2.108248335438413, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.2229206193981589, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.4199835768545142, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.1379935674230754, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.3318451870908325, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.3692497344153516, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.26475394894773835, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.3453835932908325, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.5393604742375384, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.8966528056623317, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.5331832898515019, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.36221078231655324, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 3.804017470941081, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.30177165770259706, enabled: true}
  - id: 194
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [10061]
    representative:
      id: 9976
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.8358926697272311, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -4.321906094430328, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.741253246356163, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.802242229977568, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.6137867389512839, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.8219997326288608, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.5921775609864914, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.6616985724801365, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.664289987007121, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.9131473125792327, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.21349781367724951, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 3.858515224778776, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.08727969143559766, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -3.3129952245241587, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.8937582846195913, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.583433527298606, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.7625247336440406, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.4253259262816199, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 2.2613414309755515, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.9745862839527584, enabled: true}
champion:
  fitness: 10
  generation: 3
  genome:
    id: 321
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6666351520148945, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9906077675028344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5408676367459431, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.664296269532112, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.0626388991219819, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.48180403743286515, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.648578191982244, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0737383302177301, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7682251425238467, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.40449307353511266, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4948222782266831, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.021079785028367992, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15598348118321503, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.49544176626193814, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5372554865549292, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.743357616341322, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.668817854206531, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.25940938996634477, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2541816124642147, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5492067448027753, enabled: true}
history:
  - [0, 2.7865763513102038, 0.047156231323567735, 0.3045554167932727, 0, 85, 5, 6, 20, 0]
  - [1, 2.7865763513102038, 0.06304846725192678, 0.33880685628967705, 0, 100, 6, 6, 20, 0]
  - [2, 9.945800476366475, 0.1425642052523575, 1.0295492830327322, 0, 282, 7, 6, 20, 0]
  - [3, 10, 1.0163495805019571, 2.6741791586769983, 0, 321, 3, 6, 20, 0]
  - [4, 10, 0.8286456218020082, 2.3758372679350566, 0, 452, 2, 6, 20, 0]
  - [5, 10, 0.33213433552461835, 1.255713915569383, 0, 500, 2, 6, 20, 0]
  - [6, 10, 0.3384683184754311, 1.3282807212132617, 0, 600, 4, 6, 20, 0]
  - [7, 10, 0.5752773688736961, 1.7015991018473644, 0, 700, 1, 6, 20, 0]
  - [8, 10, 0.6751908235054593, 2.086586662675819, 0, 800, 4, 6, 20, 0]
  - [9, 10, 0.7413867868228404, 2.1321404087548763, 0, 900, 5, 6, 20, 0]
  - [10, 10, 0.5619767164850414, 1.7765186464909704, 0, 1000, 6, 6, 20, 0]
  - [11, 10, 0.8214034543140996, 2.0725257251491875, 0, 1100, 7, 6, 20, 0]
  - [12, 10, 1.5562668708047556, 2.608570956385549, 0, 1200, 7, 6, 20, 0]
  - [13, 10, 1.1877049135930264, 2.5195653411817385, 0, 1300, 4, 6, 20, 0]
  - [14, 10, 0.8898561941923951, 2.286674495193027, 0, 1400, 6, 6, 20, 0]
  - [15, 10, 1.053014100399558, 2.474286368443072, 0, 1500, 7, 6, 20.01, 0.01]
  - [16, 10, 1.1375288883765555, 2.4791911896334575, 0, 1600, 4, 6, 20.01, 0.01]
  - [17, 10, 0.9803133142237767, 2.573372604338265, 0, 1709, 7, 6, 20, 0]
  - [18, 10, 1.6142072807436267, 3.2661704439887735, 0, 1809, 8, 6, 20, 0]
  - [19, 10, 1.6606688631867783, 3.1669701515740916, 0, 1926, 11, 6, 20, 0]
  - [20, 10, 2.2604381156215863, 3.4184184348284123, 0, 2000, 7, 6, 20, 0]
  - [21, 10, 1.7009118128980356, 3.058842505941808, 0, 2100, 4, 6, 20, 0]
  - [22, 10, 1.5331084585449732, 2.967067513866474, 0, 2200, 4, 6, 20, 0]
  - [23, 10, 1.4351761793504962, 2.766273722215083, 0, 2300, 7, 6, 20, 0]
  - [24, 10, 0.9375283369558849, 2.293111938859893, 0, 2400, 6, 6, 20, 0]
  - [25, 10, 1.253747584401446, 2.7759704932912306, 0, 2500, 6, 6, 20, 0]
  - [26, 10, 1.1640399396477896, 2.6768069902798524, 0, 2600, 4, 6, 20, 0]
  - [27, 10, 1.424170280374764, 2.9854363902567047, 0, 2700, 5, 6, 20, 0]
  - [28, 10, 1.2976761966573305, 2.8934670759925205, 0, 2800, 7, 6, 20, 0]
  - [29, 10, 1.1359216505446788, 2.4941945252040805, 0, 2900, 11, 6, 20, 0]
  - [30, 10, 1.677192588555194, 3.0677456911469525, 0, 3000, 5, 6, 20, 0]
  - [31, 10, 1.4432309886228634, 2.838735697259682, 0, 3100, 5, 6, 20, 0]
  - [32, 10, 1.5879182056399421, 2.9912158489956413, 0, 3200, 2, 6, 20, 0]
  - [33, 10, 1.264279669292617, 2.8542947815840183, 0, 3300, 4, 6, 20, 0]
  - [34, 10, 1.281735024728245, 2.6239711490416036, 0, 3400, 7, 6, 20, 0]
  - [35, 10, 1.3393010413212665, 2.965040047488128, 0, 3500, 7, 6, 20, 0]
  - [36, 10, 1.6853314171566935, 3.2633285682341295, 0, 3600, 6, 6, 20, 0]
  - [37, 10, 2.0516625142119924, 3.4717952970880392, 0, 3700, 3, 6, 20, 0]
  - [38, 10, 0.8454359855599799, 2.324727824144129, 0, 3800, 5, 6, 20, 0]
  - [39, 10, 1.141939107475737, 2.7534413750472613, 0, 3900, 7, 6, 20, 0]
  - [40, 10, 1.3174359494841639, 2.7717154767939305, 0, 4000, 8, 6, 20, 0]
  - [41, 10, 2.2538218658714033, 3.4272539064379695, 0, 4100, 5, 6, 20, 0]
  - [42, 10, 1.4717237542892052, 3.0687612080230178, 0, 4200, 4, 6, 20, 0]
  - [43, 10, 1.9565918170812386, 3.3752734949444387, 0, 4300, 4, 6, 20, 0]
  - [44, 10, 1.7651962493241544, 3.3711078490894164, 0, 4400, 5, 6, 20, 0]
  - [45, 10, 1.713996087763513, 3.347017592187494, 0, 4500, 5, 6, 20, 0]
  - [46, 10, 1.2225769039830583, 2.5953027903200137, 0, 4600, 4, 6, 20, 0]
  - [47, 10, 1.3362377553262939, 2.910553695863857, 0, 4700, 4, 6, 20, 0]
  - [48, 10, 0.9937013040807946, 2.512666528859187, 0, 4800, 5, 6, 20, 0]
  - [49, 10, 1.010451400088475, 2.4506889226002535, 0, 4900, 5, 6, 20, 0]
  - [50, 10, 1.1667451703410807, 2.6480985238214854, 0, 5000, 8, 6, 20, 0]
  - [51, 10, 1.327076391003046, 2.9726474724162286, 0, 5100, 9, 6, 20, 0]
  - [52, 10, 1.595084027600924, 3.0295800168428917, 0, 5200, 10, 6, 20, 0]
  - [53, 10, 1.7754945116337566, 2.8975379189537804, 0, 5300, 5, 6, 20, 0]
  - [54, 10, 1.3048247877112462, 2.729002919149027, 0, 5400, 5, 6, 20, 0]
  - [55, 10, 1.4956948479155463, 3.0567801705682203, 0, 5500, 6, 6, 20, 0]
  - [56, 10, 1.9680337623924016, 3.211585014204671, 0, 5600, 4, 6, 20, 0]
  - [57, 10, 1.6580374176741843, 3.334780414544354, 0, 5700, 4, 6, 20, 0]
  - [58, 10, 1.3379525795548408, 2.753041923328077, 0, 5800, 6, 6, 20.01, 0.01]
  - [59, 10, 1.0641769214227665, 2.3550029240654116, 0, 5900, 6, 6, 20, 0]
  - [60, 10, 1.2298098343341346, 2.631052356801763, 0, 6000, 8, 6, 20, 0]
  - [61, 10, 1.6916796337920386, 3.252702125803432, 0, 6100, 8, 6, 20.01, 0.01]
  - [62, 10, 1.7728274968821867, 3.2160076875121524, 0, 6200, 7, 6, 20, 0]
  - [63, 10, 1.5265393671323404, 2.917395960597853, 0, 6300, 7, 6, 20, 0]
  - [64, 10, 2.5323080491300702, 3.5331086008451704, 0, 6400, 4, 6, 20, 0]
  - [65, 10, 1.9148729969871636, 3.2987484516112273, 0, 6500, 7, 6, 20, 0]
  - [66, 10, 2.03112293840321, 3.241694003107313, 0, 6600, 6, 6, 20, 0]
  - [67, 10, 1.4848582388451168, 2.9287444147949304, 0, 6700, 7, 6, 20, 0]
  - [68, 10, 1.426595985685392, 2.9281861203995674, 0, 6800, 6, 6, 20, 0]
  - [69, 10, 1.5441740261567998, 3.014668068520779, 0, 6900, 7, 6, 20, 0]
  - [70, 10, 1.7484244257411317, 3.139501167147533, 0, 7000, 8, 6, 20.01, 0.01]
  - [71, 10, 2.5806243020108854, 3.7744483043719073, 0, 7106, 5, 6, 20, 0]
  - [72, 10, 1.8562139200171939, 3.3554588515972537, 0, 7200, 8, 6, 20, 0]
  - [73, 10, 2.048137762768086, 3.420034052191931, 0, 7300, 11, 6, 20, 0]
  - [74, 10, 1.8201533444074094, 3.339878723155136, 0, 7400, 10, 6, 20, 0]
  - [75, 10, 2.8459872579370877, 3.9633234329880054, 0, 7500, 8, 6, 20, 0]
  - [76, 10, 2.09926856259183, 3.4713505285091366, 0, 7600, 9, 6, 20, 0]
  - [77, 10, 1.6367640370835062, 3.2523629841698294, 0, 7700, 9, 6, 20, 0]
  - [78, 10, 2.4612962584918416, 3.6037535732324693, 0, 7800, 9, 6, 20, 0]
  - [79, 10, 1.6486714956191582, 3.141476746470794, 0, 7900, 9, 6, 20, 0]
  - [80, 10, 1.937263231553608, 3.3004227595607123, 0, 8000, 9, 6, 20, 0]
  - [81, 10, 1.6329144032078298, 2.978111038276353, 0, 8100, 8, 6, 20, 0]
  - [82, 10, 1.814069274742787, 3.028615457239869, 0, 8200, 10, 6, 20, 0]
  - [83, 10, 1.9145096496634895, 3.1295996455007455, 0, 8300, 7, 6, 20, 0]
  - [84, 10, 1.737279168518566, 2.7808721095321642, 0, 8400, 10, 6, 20, 0]
  - [85, 10, 1.937288128281858, 3.260422448747107, 0, 8500, 6, 6, 20, 0]
  - [86, 10, 1.9221051040577175, 3.3750088692309133, 0, 8600, 5, 6, 20, 0]
  - [87, 10, 1.5557468195827027, 2.8336964402972087, 0, 8700, 7, 6, 20, 0]
  - [88, 10, 1.8578027627649383, 2.980312959920252, 0, 8800, 5, 6, 20, 0]
  - [89, 10, 2.134475851255296, 3.254825139856945, 0, 8900, 8, 6, 20, 0]
  - [90, 10, 2.8100434679236583, 3.6274279024889045, 0, 9000, 10, 6, 20, 0]
  - [91, 10, 1.6518885839724597, 2.797951669275881, 0, 9100, 8, 6, 20, 0]
  - [92, 10, 1.8754854472117939, 2.9933130200698415, 0, 9200, 7, 6, 20, 0]
  - [93, 10, 1.876970347814623, 3.318980541250017, 0, 9300, 9, 6, 20, 0]
  - [94, 10, 1.807594968122811, 3.2899782623293947, 0, 9400, 7, 6, 20, 0]
  - [95, 10, 1.6031630745886327, 3.0238323112014256, 0, 9500, 7, 6, 20, 0]
  - [96, 10, 1.8620358660084426, 3.1276237686575192, 0, 9600, 10, 6, 20, 0]
  - [97, 10, 1.693264824857951, 3.281957844678331, 0, 9700, 10, 6, 20, 0]
  - [98, 10, 1.9794049769849715, 3.5582263129227862, 0, 9812, 9, 6, 20, 0]
  - [99, 10, 1.6099503760692115, 3.381305962131106, 0, 9900, 11, 6, 20.01, 0.01]
# checksum fnv1a64 6c1201fdf54bfacd
