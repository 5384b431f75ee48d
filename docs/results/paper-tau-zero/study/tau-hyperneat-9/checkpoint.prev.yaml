taugait_checkpoint: 1
generation: 99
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

rng: 12468678343929487602 6043474047704009493 3162598455030505516 7449543051310347711 17817845117401956095 17238714715296423219 15819687566600539023 1290017598831477935 15777928351143459475 4522716487696302578 16810648753499372854 16672752445627752326 13053225150593076436 6418138299104966110 14409394073030530759 3868249525533569969 10852820713306481546 14105030480179305755 6293685637207571225 797976064193995663 6888610716834186071 16934260009347739900 7473413428793942228 3562472969546932127 12575134056614639960 17755311315238468486 2202000482168909745 5927436852182030171 14079390815789636092 2305528333247270726 12731628086281430936 11224018305270782876 10179047499791516357 10908220181983480592 5534165413263649362 17036453614771705068 5578821706833395644 12073610046919306005 667110863859210866 17725390653398910861 18104440464441401186 2330106150053666544 7824456998009598270 8662657069519058804 15849131993353263549 9444991419130492103 16084920056611166043 299866290904927065 6507422909021035138 15172615590179676779 2738494945215382141 14376403435714601781 18229470768792803382 5954404821544150746 6906466297501646390 16781659034295555091 8613866601983586320 15588942275764519855 18257420793789983480 12441936354849827684 7510413510083253816 9003432858457422545 2525557798970079248 13999008171209623882 10439719939215336390 10129801598333564416 748725718927242910 17599300055563043277 8827683902962579074 16732530417245912589 2656776058691290872 6367075162690232346 8736308125901432471 10448472962101665782 3594377992455524966 12426875318172674491 8533076535341354430 13666658780031253391 4990957812446106189 4429528055963175728 1965122439551615236 13915662244063709149 2670670152788525625 17353757786578403172 2623541156741202982 14480489722739343347 4591512409819290101 11098549810662611814 6794592089089409091 14218852693694865864 7866040686204975964 11390243427767960055 6158486563143047576 4554557640279376831 4196491011004286222 194720878212763906 2761754854385125166 2221001049401351317 4794398572951373978 16263946981003881044 1225862819569151489 10775496513192603924 7634392217799628363 9141458110802585805 8544282654242927383 1018020851092043652 4542202225627783663 7367109974620606741 5027920712335636857 15550391943063849520 5094717951755625557 10148137498481797793 2978283055452763331 13727277308388672485 14108199736828527543 273872108099075000 12223294887508154088 1889107043796077712 18127616793573932817 2345504296546072650 14179413827976394524 604236323719530784 1954454519297718474 11483886307939194715 17425393324376762586 14563207750567539880 11478306543876843886 7747947885246547697 11077342596001504658 4443515396374964848 17246433521093483447 1963991921461681545 8169561775350500398 1105906496493802937 2146776837392047731 4504583965929342899 12858996438686272992 4150112435907713256 6336093524658630650 8921902075016919853 4637359365673839244 8846591024794954994 2528016251714156782 3977111817741180899 11858335238527863157 4669448413776389467 3065148626343796972 3499115137883871801 5364697802793134494 2567100712507992004 17038955100514631728 14240465517558619171 17730882832185951894 1061431419610471357 7182499636186471549 16791024728295905950 12079259560060187252 15818969462274581884 15136687680243966680 10216923080187169794 7695346106848942098 1609144039189482199 15721520234013423612 8023766321489970396 1602943370060478634 8181928450570897566 2627879060875130779 440007865289229120 11782141349310580502 4580827618305326933 4519070083123052654 6678424010449135666 4580402680782445022 5974629910501048976 16210929260144937726 11126959394156134532 6552064632621315419 15944895261800672004 13893963194471852918 17201597680019932674 7266366202146484985 8892193713668196180 15141644252586222833 9870949036729654681 16965645176586492153 491685182237889975 7094247823010574946 6184752229182460751 3875655923285834396 11896583718555728900 8276302349278181755 91179497471202984 13936707568782355348 870612232187192236 3553215116911731177 149332399781731447 10693883596167816565 9620795339824274536 15986208480182875725 17295138167286911443 822255127408342676 18377591668840260212 17982067265515827721 12705982046625811463 5140484479583153182 17335021523479304772 4184207388842669615 1613194671975240805 11955486115736455400 17939090489745244495 2996688871474398607 13369149198205905631 8332528204103338099 7929143052354842616 462291685125616727 2343610748346185797 8593884260710255188 4773443170995211269 16370106756793823048 4297079823194895363 6813728725880102720 11719593450012559571 7144408256783516877 2599353851714022744 504068816964682440 4377799386168817015 6888546277850605620 7533966730117281692 8762057325091558373 403570455483897445 14564986375691606198 4831042961976695369 1627889975364289485 11264048369337084843 8645746100491453189 7532864885805787175 15075785080246993911 5089344757086231102 63342284264964447 3223204348719007243 426938324707609894 2030936910986244481 16052915284572058825 16189905020801536934 5312123404447221766 11518942871176670529 3319913882101986776 6029920600518985751 4282106761134717895 603522246980244139 10029373367828461823 6017795217081407506 4706708495963234183 17634489073493073467 7938325229251440466 11274934289157132178 6245287016398950679 1322038055997662695 2220981966746215809 10995786171975877271 18146072198874028004 18096553714179066829 16681352356344244065 4287064451445704263 10563892258855249101 12410989694199900354 10124553134037887466 15864399731183203718 9191218234896047163 7119354477378183660 15411419880480256130 15773693098916977737 5599154227933176625 742199015694612861 13281922245598213264 6000366943205019242 954814864234274681 16744624142122406389 8508106502976442294 16678866423204106061 4332557094915006777 6323326327972737033 1958796941691055841 12865557672329213684 15403515106898375483 3736792930902350329 10593704860164201750 6582393987744868612 466515297474011751 7399483471420208787 17927457232319039137 16340346594547866969 16760558755273340480 7395099169619296600 5835121671774390194 9418226342549265228 15440382804904697558 16225120496470300932 17506243703089722516 14923621261265321092 17225693665512939944 13977164208219684292 12963500565155181136 5963558884936943302 18088418561676814688 272127319374953872 15031858886410762208 3901935679101715342 10010608753231781965 5906513853425921351 13257504594254424111 11751403950784539367 186
next_genome_id: 10000
next_species_id: 128
threshold: 6
innovations:
  next_node: 17
  next_innovation: 36
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 14, 30], [0, 16, 34], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 10, 22], [1, 13, 28], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 12, 26], [3, 15, 32], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 9, 20], [4, 11, 24], [9, 6, 21], [10, 6, 23], [11, 8, 25], [12, 5, 27], [13, 5, 29], [14, 5, 31], [15, 6, 33], [16, 8, 35]]
  splits: [[0, 5, 14], [0, 8, 16], [1, 5, 13], [1, 6, 10], [3, 5, 12], [3, 6, 15], [4, 6, 9], [4, 8, 11]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.450030114239962, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6807215135982404, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.329960181700537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.708697042448367, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2890742485141526, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0814163195202443, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2283464344663274, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7189856247636337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5297231423854203, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9500807398124834, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7200817542359823, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4460914768459938, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7536045269589482, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.40572320561733133, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2516286137690544, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5264502029253104, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7480935959394268, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.5176798263521056, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.904371598442887, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4454785404377275, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2479800705344535, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3925974163734804, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.670855647452175, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9272111793742444, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7809982451779032, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0814163195202443, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2283464344663274, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7189856247636337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24675601203841468, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3515005229470938, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1296275608018052, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.140083327847626, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7536045269589482, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.40572320561733133, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0599068748461735, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9969557643456204, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7480935959394268, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.33232206944056, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.9155360211793484, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5163333852446986, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4719247689439023, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3925974163734804, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9694086459203333, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9272111793742444, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7384185058751047, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.534018106426411, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08883614737788662, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7189856247636337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24675601203841468, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0654868009800025, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1296275608018052, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.140083327847626, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7536045269589482, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.067865301885745, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5221070400038434, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9969557643456204, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7480935959394268, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.475222954275458, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.9155360211793484, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9467822039172958, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.3877595576282005, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3925974163734804, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1112227749068646, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0735688572676136, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3460723145630913, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0814163195202443, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6018529654797025, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7189856247636337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9666509336706826, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4581660531633329, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1296275608018052, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.140083327847626, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7536045269589482, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.40572320561733133, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.436445793188445, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7396993344652512, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.648622104705771, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.475222954275458, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2957002274386579, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4454785404377275, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7011932581597384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3925974163734804, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.473874879739634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.133920309150779, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5054085058531903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0814163195202443, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.300920844504289, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7189856247636337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7358755352185304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0654868009800025, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1296275608018052, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.140083327847626, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7536045269589482, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.40572320561733133, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.436445793188445, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9969557643456204, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7480935959394268, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.475222954275458, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.9744013789530337, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2964762732506734, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7011932581597384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0701981786297816, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9682400810869893, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9272111793742444, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3460723145630913, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8998766448078978, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6043195933945423, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7189856247636337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3518384720002421, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0654868009800025, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7139779705385055, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.140083327847626, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.15069033584870972, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.40572320561733133, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2516286137690544, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.0898696944816666, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7480935959394268, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0022657142577133804, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.9155360211793484, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4454785404377275, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.1853905090339643, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6807215135982404, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.490609155233429, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.40089416500632913, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2890742485141526, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0814163195202443, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2283464344663274, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.0539105332776493, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7196043161132235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9500807398124834, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7200817542359823, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4460914768459938, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7536045269589482, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.40572320561733133, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2516286137690544, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7396993344652512, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9842302461375667, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0022657142577133804, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2957002274386579, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4454785404377275, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.1853905090339643, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0472831524167017, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.837755410319549, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7923137631447283, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.336563206085969, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8580480468403666, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6043195933945423, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7189856247636337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24675601203841468, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.072878878772019, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1296275608018052, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.06141978196333492, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9860465587957079, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.168532280982859, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.436445793188445, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.6332936036752561, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7480935959394268, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.475222954275458, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.855758762642248, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4454785404377275, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7011932581597384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3925974163734804, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.473874879739634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9272111793742444, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.336563206085969, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0814163195202443, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2283464344663274, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7189856247636337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2996109147358032, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1074229981202885, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1296275608018052, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4460914768459938, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7536045269589482, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3064532441395775, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9458732308096787, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4078781116483186, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7480935959394268, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.475222954275458, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.904371598442887, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4454785404377275, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9768620976572537, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3925974163734804, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.473874879739634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9272111793742444, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.336563206085969, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0814163195202443, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5162126693686545, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7189856247636337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24675601203841468, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0654868009800025, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1296275608018052, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.140083327847626, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7536045269589482, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.40572320561733133, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.791151750441664, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9969557643456204, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7480935959394268, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.475222954275458, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.9155360211793484, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4454785404377275, enabled: true}
  - id: 9910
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
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.1853905090339643, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4866201044164293, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.490609155233429, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8093965755828869, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1439943268186181, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8580480468403666, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6043195933945423, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.944410458761403, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7196043161132235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4702661850366696, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6880461398009458, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.06141978196333492, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0436722519062198, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.168532280982859, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2516286137690544, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7396993344652512, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5755100666996458, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.254766646161388, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5784530081149186, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4454785404377275, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.450030114239962, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6807215135982404, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.329960181700537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.40089416500632913, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2890742485141526, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0814163195202443, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6043195933945423, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.8017163871145656, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5297231423854203, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4702661850366696, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6880461398009458, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4460914768459938, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1469470266144826, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0097766121641532, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7674632245501338, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7396993344652512, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1302321403545288, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.5176798263521056, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2957002274386579, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4454785404377275, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.450030114239962, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6000031036980025, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.329960181700537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.708697042448367, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2890742485141526, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0814163195202443, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7475174623233449, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7189856247636337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5297231423854203, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9500807398124834, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7321682166317836, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0755672425806198, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7536045269589482, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.40572320561733133, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2516286137690544, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5264502029253104, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2841366842296047, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.9040061936210475, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.904371598442887, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3294066652081822, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.222808550227501, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3925974163734804, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.473874879739634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8093965755828869, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2888920179889345, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8580480468403666, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10088139112572064, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7189856247636337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9180197592167594, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5060425482534208, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.054748817475552936, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2756531664699151, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7536045269589482, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.40572320561733133, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.436445793188445, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9969557643456204, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.0616747551500364, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -4.3232837125021755, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.9155360211793484, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4454785404377275, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.1853905090339643, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0472831524167017, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.490609155233429, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8093965755828869, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3460723145630913, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8580480468403666, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6043195933945423, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7189856247636337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5557938663072443, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5060425482534208, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5262012535182213, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.06141978196333492, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7669805522601506, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5716895953825696, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2516286137690544, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7396993344652512, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.152808796427228, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3644090199443013, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7646651097873476, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8849181811136715, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.1853905090339643, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5370073769138044, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.780741987819489, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8093965755828869, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2890742485141526, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4754642235987531, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6043195933945423, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7189856247636337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5297231423854203, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.716741174434529, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7200817542359823, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4460914768459938, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9860465587957079, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.168532280982859, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2516286137690544, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3912866459858904, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7480935959394268, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.815946121994738, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7646651097873476, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4454785404377275, enabled: true}
  - id: 9916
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
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.1853905090339643, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0472831524167017, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.780741987819489, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.40089416500632913, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0499060746258384, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7769009123040679, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6043195933945423, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.686534599188449, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7196043161132235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5060425482534208, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6880461398009458, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.06141978196333492, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.06919719644654665, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.36493810138648436, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2516286137690544, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7396993344652512, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.648622104705771, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0022657142577133804, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.05411701986202905, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4454785404377275, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.216484846291851, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.41057816535144376, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.490609155233429, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.40089416500632913, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3460723145630913, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8580480468403666, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6043195933945423, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.16480762973535, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7196043161132235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4702661850366696, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6880461398009458, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.18317925717710154, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.15069033584870972, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.34298813095891173, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2516286137690544, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7396993344652512, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.648622104705771, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0022657142577133804, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2957002274386579, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4454785404377275, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.450030114239962, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.46402881433668447, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.776686778679052, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.708697042448367, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2890742485141526, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.19167351928283238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2283464344663274, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7189856247636337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.18046883729916657, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0654868009800025, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1296275608018052, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.140083327847626, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7536045269589482, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7214274776373557, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9884523721376195, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9969557643456204, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7480935959394268, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.5176798263521056, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.9155360211793484, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4454785404377275, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.450030114239962, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6807215135982404, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.329960181700537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.08171403495116869, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2890742485141526, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0814163195202443, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2283464344663274, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.664275761490863, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.547615963955809, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9500807398124834, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.15932741160005237, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4460914768459938, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.6662918831250135, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.40572320561733133, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3208737339489427, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.6914503279615456, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7480935959394268, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.5176798263521056, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.904371598442887, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4454785404377275, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7011932581597384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4717107914644638, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.473874879739634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9272111793742444, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.336563206085969, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0814163195202443, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2283464344663274, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.8427392365593684, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24675601203841468, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0654868009800025, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7667962402407239, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.140083327847626, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.794597515653703, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.15555044290886133, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.436445793188445, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8183922800160548, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0678378678218232, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.475222954275458, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.308390112369499, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4454785404377275, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7011932581597384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3925974163734804, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.473874879739634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3903828523115718, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.336563206085969, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22578547766370316, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6043195933945423, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.85157504773829, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4255465909336607, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0654868009800025, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9414202933447142, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.38734068844369746, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.15069033584870972, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.134162415963162, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2516286137690544, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8981181031043001, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8501916497796671, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0513662767970935, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8706195135169705, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1810727216557491, enabled: true}
  - id: 9922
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
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.1853905090339643, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0472831524167017, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.329960181700537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8093965755828869, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5239532554633672, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9857935923998247, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2283464344663274, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7189856247636337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5557938663072443, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9956179600848508, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6880461398009458, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.06141978196333492, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9860465587957079, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7128185226752672, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2516286137690544, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.6332936036752561, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7480935959394268, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4928362580885435, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7646651097873476, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4454785404377275, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7889400865720608, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2750227510331977, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8479569840063579, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2218671454667882, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.161837006581996, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2928707246763902, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2321480022346678, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5316656738153314, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7138565331937254, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1239839662681667, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1046954847510442, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.47031629773374156, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.605710438999442, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.343697097692489, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5373907290514905, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.935552106476553, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.31956989545412795, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6160118615909493, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.40402873067241274, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4701098863627885, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6566181393031085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.7551817008175026, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0147519272731809, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.20143710715976468, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.742568316781063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2928707246763902, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2321480022346678, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.4469416672851154, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7138565331937254, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1239839662681667, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1046954847510442, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9305953331412409, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.880654425300937, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.5858234772709823, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5373907290514905, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.935552106476553, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.31956989545412795, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0464444897585958, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2057490846282759, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4701098863627885, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6566181393031085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.6626422032350052, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8763416979551828, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2218671454667882, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.742568316781063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2928707246763902, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2321480022346678, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5341406045824866, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.612735067375076, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1239839662681667, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.991776636925549, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9305953331412409, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.880654425300937, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.343697097692489, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5373907290514905, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.935552106476553, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.31956989545412795, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.09151263808749488, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2057490846282759, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4701098863627885, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.29887709189415, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.7551817008175026, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0147519272731809, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2218671454667882, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.742568316781063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2928707246763902, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2321480022346678, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5316656738153314, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7138565331937254, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1239839662681667, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1046954847510442, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9305953331412409, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.880654425300937, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.343697097692489, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5373907290514905, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.935552106476553, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.31956989545412795, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6160118615909493, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2641208311307451, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2366826922755748, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6566181393031085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.7551817008175026, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0147519272731809, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2218671454667882, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.742568316781063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2928707246763902, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2321480022346678, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5316656738153314, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7138565331937254, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1239839662681667, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1046954847510442, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0236206170832258, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.880654425300937, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.343697097692489, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7401360099638226, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.935552106476553, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.31956989545412795, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.35367941129169544, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2057490846282759, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4701098863627885, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6566181393031085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.770129043937209, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9888696561414798, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.35211402137041914, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.742568316781063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2707432350651998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9860106619671525, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5316656738153314, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7138565331937254, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1239839662681667, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.479239071423565, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0807115400350535, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.880654425300937, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.293224839742159, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5373907290514905, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.935552106476553, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.31956989545412795, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6160118615909493, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2057490846282759, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4701098863627885, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6566181393031085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.857194020428282, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0147519272731809, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2218671454667882, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.742568316781063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2928707246763902, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2321480022346678, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.1599390092656052, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7138565331937254, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1239839662681667, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2463119774257803, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9305953331412409, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.880654425300937, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.343697097692489, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8173286413316259, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7233692243572087, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.09174625932051711, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6160118615909493, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2057490846282759, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4701098863627885, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6566181393031085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.83244591263404, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0147519272731809, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2218671454667882, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.742568316781063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2928707246763902, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6928613678084167, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5316656738153314, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7138565331937254, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1239839662681667, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1046954847510442, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9305953331412409, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.880654425300937, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.9434508033492146, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5373907290514905, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0669102522930345, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.31956989545412795, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0262211071092406, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4939234432957307, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4701098863627885, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6566181393031085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.7551817008175026, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0147519272731809, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6434970347316396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.742568316781063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2928707246763902, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2321480022346678, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5316656738153314, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7138565331937254, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1239839662681667, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1046954847510442, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9305953331412409, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.880654425300937, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.343697097692489, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5373907290514905, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.935552106476553, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.31956989545412795, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6160118615909493, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2057490846282759, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4701098863627885, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6566181393031085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.7551817008175026, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0147519272731809, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3886182023618918, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.742568316781063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2928707246763902, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2321480022346678, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5316656738153314, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7138565331937254, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1239839662681667, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1046954847510442, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5220691428337922, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.5356958207332383, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.343697097692489, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5373907290514905, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.935552106476553, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.31956989545412795, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6160118615909493, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2057490846282759, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4701098863627885, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6566181393031085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.7551817008175026, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0147519272731809, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2218671454667882, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.742568316781063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2928707246763902, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2321480022346678, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7470017347238276, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7138565331937254, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1239839662681667, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1046954847510442, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.129555705987082, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.880654425300937, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.1002324360712987, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0289925423856583, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.935552106476553, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.31956989545412795, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6160118615909493, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2057490846282759, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4592633294446578, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6566181393031085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.550569820435347, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0147519272731809, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2218671454667882, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.742568316781063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5446163654258884, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2321480022346678, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5316656738153314, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7138565331937254, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1239839662681667, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1046954847510442, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9305953331412409, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.5725005881075607, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.5625273899879635, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5373907290514905, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8323901396243694, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.31956989545412795, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6160118615909493, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4781301091336413, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5170948725102056, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6566181393031085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.308005702735877, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0147519272731809, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2218671454667882, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.742568316781063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.47688508662621454, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2321480022346678, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5316656738153314, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7138565331937254, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12105846461934694, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1046954847510442, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2167823085536615, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.880654425300937, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.343697097692489, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9284071033869061, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.935552106476553, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.31956989545412795, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6160118615909493, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5140067978264901, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3167295828876885, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4395627607600843, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.7551817008175026, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0147519272731809, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.09355413897635403, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.742568316781063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.029137030755891802, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2321480022346678, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5316656738153314, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6109440073929648, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1239839662681667, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8586783337139192, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8350682664769336, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.880654425300937, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.343697097692489, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0165520684109721, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.935552106476553, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6311372986146505, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5327570335925547, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2057490846282759, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4701098863627885, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6566181393031085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.7551817008175026, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0147519272731809, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2218671454667882, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.742568316781063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2928707246763902, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2321480022346678, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5316656738153314, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7138565331937254, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1239839662681667, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2159575092357269, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9305953331412409, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.194248691710213, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.343697097692489, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5373907290514905, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.935552106476553, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6274416825206114, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6160118615909493, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1321297328025406, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4701098863627885, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6566181393031085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9306567756283632, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0147519272731809, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2218671454667882, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.742568316781063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22545912917724803, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7905658883229282, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5316656738153314, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7138565331937254, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1239839662681667, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1046954847510442, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.21503931371107632, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.880654425300937, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.343697097692489, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5373907290514905, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.935552106476553, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.31956989545412795, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.21781003697984613, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2057490846282759, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4701098863627885, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6566181393031085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.7551817008175026, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0147519272731809, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.05953798949500674, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.742568316781063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2928707246763902, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2321480022346678, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.4618522642024567, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7138565331937254, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1239839662681667, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1046954847510442, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9305953331412409, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.880654425300937, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.343697097692489, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5373907290514905, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.935552106476553, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.31956989545412795, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6160118615909493, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2057490846282759, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.23955823131742734, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6566181393031085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.7551817008175026, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0147519272731809, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.25057070513738045, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.742568316781063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2928707246763902, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2321480022346678, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5316656738153314, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7138565331937254, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1239839662681667, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1046954847510442, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9305953331412409, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.880654425300937, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.343697097692489, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5373907290514905, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8179977697617842, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.31956989545412795, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6160118615909493, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2057490846282759, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4701098863627885, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6566181393031085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.7551817008175026, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0147519272731809, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2218671454667882, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.742568316781063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3583784808568336, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2321480022346678, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7555504132336504, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.00559276807422, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.020715855429897123, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.658982739034309, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9305953331412409, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.0173296938072385, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.0450305258773542, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5373907290514905, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4783768824708362, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.31956989545412795, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5593750599668814, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2057490846282759, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4701098863627885, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8134707527763446, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5589908751078834, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.1195217310507775, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7948297383067326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9297674759381096, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09553170213667878, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9067109419313013, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8956168968231946, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5060175689945497, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.9542530190694145, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8360620824540135, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3932511114485648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1341961023540237, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6183522032969366, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8234320608523026, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4201317121688249, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.12833994273307492, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.250859521353078, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2929223067927358, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3309212608322734, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8134707527763446, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5589908751078834, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.30990074536874856, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5226866397490415, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9297674759381096, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09553170213667878, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7445493516044157, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.13413127839727368, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5060175689945497, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.2013091107685683, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7039575425063194, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7687427085151405, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1341961023540237, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3682652048409825, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8234320608523026, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4309553008384854, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3618959842860218, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4282006692174386, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.017665331327313516, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8758713492919821, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1059061952928473, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9166593245131809, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.1195217310507775, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.09480654497169624, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9297674759381096, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09553170213667878, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.006248396274414, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2081476308743585, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.358685231617841, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.2013091107685683, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5990281877594997, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7417956594034452, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1341961023540237, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.588479710190035, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2261422018756702, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2546698077511478, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.378545607291018, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06218778108584466, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.04950567308247332, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.43299209665245575, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8134707527763446, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5589908751078834, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.1195217310507775, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7589345967306538, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0845242715506835, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2407389230832438, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9067109419313013, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8956168968231946, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5060175689945497, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.9542530190694145, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8360620824540135, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9246799985717231, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1341961023540237, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6183522032969366, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8234320608523026, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4201317121688249, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.12833994273307492, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.6340715592553177, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06933513481156883, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3309212608322734, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8134707527763446, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08657563565036808, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.47359635488385754, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7948297383067326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9297674759381096, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09553170213667878, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7251678760612601, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.13413127839727368, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2171729367552162, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.092059122293887, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5990281877594997, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7417956594034452, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1341961023540237, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.588479710190035, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.174464526275636, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8886719396676568, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.12833994273307492, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.4823512159007146, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2929223067927358, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3309212608322734, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8134707527763446, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5589908751078834, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.1195217310507775, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7948297383067326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9297674759381096, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09553170213667878, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9067109419313013, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8956168968231946, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5060175689945497, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.9542530190694145, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8360620824540135, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3932511114485648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1341961023540237, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6183522032969366, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8234320608523026, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4201317121688249, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.12833994273307492, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.5877567008552584, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.14709074286922402, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8587688231619321, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8134707527763446, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5589908751078834, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.30990074536874856, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0996393431923535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9297674759381096, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09553170213667878, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2414461889319557, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5545035201309707, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.22628585979018356, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.2013091107685683, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7039575425063194, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3932511114485648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1341961023540237, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3682652048409825, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8234320608523026, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4812895903257435, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.20417892984824526, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4282006692174386, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2929223067927358, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.22251598172222353, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8134707527763446, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5589908751078834, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.1195217310507775, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7948297383067326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3113586929434482, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09553170213667878, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9067109419313013, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8956168968231946, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5060175689945497, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.9542530190694145, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8360620824540135, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1563542293828681, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.666453639787917, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.6889675387470615, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8234320608523026, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4201317121688249, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.12833994273307492, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.250859521353078, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2929223067927358, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3309212608322734, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8134707527763446, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8901249016874226, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.1195217310507775, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8176960878903092, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9297674759381096, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09553170213667878, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9067109419313013, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4214685447890387, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.09746813613363192, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.2013091107685683, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8360620824540135, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.37193265816298826, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1341961023540237, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8364597421024724, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8234320608523026, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.390903614313439, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2918973687824167, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4282006692174386, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8041783261363871, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.12378963525730025, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8134707527763446, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9166593245131809, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8918112032579133, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3133192366506206, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9297674759381096, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06197962203015839, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7445493516044157, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.13413127839727368, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.22628585979018356, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.2013091107685683, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7039575425063194, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3932511114485648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1341961023540237, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.3238774150466854, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8234320608523026, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4572436890891487, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.20417892984824526, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2689851682030152, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2929223067927358, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.011672304980821946, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8134707527763446, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5589908751078834, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.1195217310507775, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4073433964364748, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9297674759381096, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09553170213667878, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7445493516044157, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.13413127839727368, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8609398347505143, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.2013091107685683, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9068525864340112, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3932511114485648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1341961023540237, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6255438336354624, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8234320608523026, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4572436890891487, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.12833994273307492, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.38301926109868517, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2909956885531509, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8758713492919821, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8134707527763446, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8889411326334176, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.1195217310507775, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7948297383067326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9297674759381096, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.49259327179821827, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7445493516044157, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.13413127839727368, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5060175689945497, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.2013091107685683, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5990281877594997, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3932511114485648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1341961023540237, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8009705984498212, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8234320608523026, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4572436890891487, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3618959842860218, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06218778108584466, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2929223067927358, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.08377317406063736, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1586143052531437, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0311699817114284, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.30990074536874856, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.298732644842553, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9297674759381096, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09553170213667878, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7445493516044157, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1585766133534965, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5060175689945497, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.2013091107685683, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8294323584690844, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7417956594034452, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1341961023540237, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.588479710190035, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8234320608523026, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4572436890891487, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3618959842860218, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4282006692174386, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2929223067927358, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8758713492919821, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8134707527763446, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9166593245131809, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.1195217310507775, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0478639523199198, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9297674759381096, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09553170213667878, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7445493516044157, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.35736505235262944, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5060175689945497, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.2013091107685683, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7684135523758395, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7417956594034452, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1341961023540237, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.588479710190035, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8234320608523026, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4572436890891487, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.03490275917222724, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06218778108584466, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.017665331327313516, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8178399262622935, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8134707527763446, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3934326590702074, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.1195217310507775, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7948297383067326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9365149164600757, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09553170213667878, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5049994782294391, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8956168968231946, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7167001676775575, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.747757228970847, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.33340377437020463, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3932511114485648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1341961023540237, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6183522032969366, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8234320608523026, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4201317121688249, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.12833994273307492, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.7462600589191015, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2929223067927358, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8674519995954444, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8134707527763446, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9166593245131809, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.1195217310507775, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.39579684882463684, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6435663831307314, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09553170213667878, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7445493516044157, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7122725335163274, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5060175689945497, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.2013091107685683, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8360620824540135, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7407172458902763, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1341961023540237, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.228449255071972, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8234320608523026, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4572436890891487, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.12833994273307492, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06218778108584466, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2929223067927358, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8758713492919821, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8134707527763446, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.462637940584954, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.1195217310507775, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7948297383067326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9297674759381096, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6738369693653774, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7445493516044157, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6235287205261795, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5060175689945497, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.9542530190694145, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6138625470681109, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7417956594034452, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9700909633329926, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.588479710190035, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.12675773883106323, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4201317121688249, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3618959842860218, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06218778108584466, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.017665331327313516, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3708696123938746, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8134707527763446, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5589908751078834, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4710943879092427, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5226866397490415, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9297674759381096, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09553170213667878, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7445493516044157, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8956168968231946, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.22628585979018356, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.2013091107685683, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7039575425063194, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4185478713617803, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6463662207276526, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3682652048409825, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8234320608523026, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4572436890891487, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.20417892984824526, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4282006692174386, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2929223067927358, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.12378963525730025, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.662708336224755, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.26895093880062526, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.30990074536874856, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5226866397490415, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9297674759381096, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6073797351750003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7445493516044157, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8956168968231946, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.22628585979018356, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.0888863827672135, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8188071450531194, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3932511114485648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1341961023540237, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3682652048409825, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8234320608523026, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5764664448800987, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.45851773963618925, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.16932827464138733, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2929223067927358, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.12378963525730025, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.022180364944008, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8362919581381205, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.3417270461397974, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5226866397490415, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9297674759381096, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.41769160277807843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7445493516044157, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8956168968231946, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5060175689945497, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.9542530190694145, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8360620824540135, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3932511114485648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8864516558317023, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6183522032969366, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8234320608523026, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7661659207249933, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.20417892984824526, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7620060017713589, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2929223067927358, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9176851766066374, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0166660305170597, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3666712891652926, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.916750433746742, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3002080747362884, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.16065304635359556, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2179305099319695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1545406179269042, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.703671541232697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.352064047437408, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7146154839986003, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.14565236957325817, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4363240246288116, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8140899713054948, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0485887104810225, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1556784758554433, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3477086137759432, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.07606860142699111, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0087796625293604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5811625161113335, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3350307891622766, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1672056366802276, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3666712891652926, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9989925885350246, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5885344410025635, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.16065304635359556, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2179305099319695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1545406179269042, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.703671541232697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.22307503842920834, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7146154839986003, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.019599949962606805, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7186391664168763, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8140899713054948, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0485887104810225, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.0104074318525025, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.04172848886089775, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.07606860142699111, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.3215942091757946, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5811625161113335, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3350307891622766, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.46699655381512895, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7777354181438756, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7581922686750437, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5981489032488239, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.16065304635359556, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9593584250456209, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1545406179269042, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.703671541232697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.873816828233414, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7146154839986003, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.14565236957325817, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4363240246288116, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.6565382357147371, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0485887104810225, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1556784758554433, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4540811455494308, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.43602402170623816, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0087796625293604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5811625161113335, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0613499120955243, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0166660305170597, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3666712891652926, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.916750433746742, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3002080747362884, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1531479199227939, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2179305099319695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1545406179269042, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.703671541232697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.352064047437408, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7146154839986003, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.14565236957325817, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2273497130488313, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8140899713054948, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0485887104810225, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1556784758554433, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3477086137759432, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09557276806095988, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0087796625293604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.45219193900646315, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1622523579994417, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5970567368119841, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0549231513656556, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5393955862758397, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3002080747362884, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.16065304635359556, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5404961805125517, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1545406179269042, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5489513917082316, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.523993954794808, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0354258812902029, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.14565236957325817, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4363240246288116, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.6565382357147371, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4215366241138738, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1556784758554433, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8430908562708312, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1775433673562221, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0087796625293604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7871024765815661, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0613499120955243, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.09156203686922315, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3666712891652926, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.916750433746742, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2009182315490491, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.16065304635359556, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2179305099319695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1545406179269042, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.703671541232697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24260817493093384, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7146154839986003, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4174765918600491, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8250976905270195, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.9004013848274806, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.170117515691851, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.36924590200621443, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4013405458124583, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.07606860142699111, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0087796625293604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5811625161113335, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3350307891622766, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.46699655381512895, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3666712891652926, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.0594204057351884, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3002080747362884, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31539612717407167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2179305099319695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7162553843603197, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5489513917082316, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.576276553951486, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9929014403136481, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7636532998665111, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4363240246288116, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.635156884707494, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6775351901931801, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.20318356752570077, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.22151502910390264, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.17185973495135076, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9701075796876417, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.10331430045898493, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3350307891622766, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.46699655381512895, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3666712891652926, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.0594204057351884, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.581912946025872, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5524960271775847, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2764922072208242, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1545406179269042, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0020551127076245, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.523993954794808, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7146154839986003, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.14565236957325817, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4224741773289202, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1863358002946716, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0485887104810225, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1556784758554433, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1575537379217155, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.07606860142699111, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.634916693482311, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5811625161113335, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0538916419179025, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0166660305170597, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5993260132413762, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4373523257078658, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.736466514969689, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.16065304635359556, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2179305099319695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1405219267959839, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7522955361465329, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7743787453719062, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7146154839986003, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19848634645134322, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5893152277280918, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.6001839858189912, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0485887104810225, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1556784758554433, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3477086137759432, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.07606860142699111, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0087796625293604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.11708674653494239, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3350307891622766, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.46699655381512895, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3666712891652926, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5989575703331655, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2009182315490491, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.16065304635359556, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6743833369383927, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.5068453613224744, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5489513917082316, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4381561367979174, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3338382523042682, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.14565236957325817, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8432526849726437, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.9004013848274806, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.29904234886189696, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.8540131680133543, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.24631622485353746, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.07606860142699111, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9701075796876417, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5081567924968983, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3350307891622766, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0166660305170597, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3666712891652926, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5485497850755046, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3002080747362884, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.16065304635359556, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2179305099319695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8034834856088797, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.703671541232697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.352064047437408, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8003441313066313, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4598432573642345, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4363240246288116, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.850609302371114, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5751876790765056, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1556784758554433, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3477086137759432, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7715229836254512, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8998252400141553, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5811625161113335, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.317007713393741, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.504485950242534, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3666712891652926, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5989575703331655, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3002080747362884, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31539612717407167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.293149239320918, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.70987839151322, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.270403232402439, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.523993954794808, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3338382523042682, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.14565236957325817, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8250976905270195, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.6565382357147371, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0485887104810225, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1556784758554433, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4013405458124583, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4288531750453519, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.765388691236206, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5811625161113335, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0613499120955243, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.504485950242534, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6400848344790373, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.425569424688054, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2009182315490491, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4331047959321313, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2179305099319695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.5068453613224744, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8011068782517161, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3309053843349737, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0242742096381736, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.14565236957325817, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5203627199868506, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.422788767200731, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.29904234886189696, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.20318356752570077, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4013405458124583, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3355778533693008, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9701075796876417, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8747753608013402, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3350307891622766, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0166660305170597, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.601246579636746, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9671080013876692, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3002080747362884, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9842718990802205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.34428319370493, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.085754805938099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3532064232103256, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3279196768044582, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.797291689865706, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6692646895428704, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.2218327071981863, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.1040213752422776, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.727784355363249, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2556245619643487, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7121976757733179, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.039832938476026925, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.12423282858706564, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.1417774338569666, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.699065428732823, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0166660305170597, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.601246579636746, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5985357544433394, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5959124227580819, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9842718990802205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.031868898258433, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.023040721280787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6470477211158414, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.07712553112313547, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.797291689865706, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.933256379651227, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.316271450841391, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.398149690336131, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.727784355363249, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2556245619643487, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.46926820318815554, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7870970064687837, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.27694058623057954, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3171291075004552, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.699065428732823, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7354050126081805, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.601246579636746, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.118250692616983, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3002080747362884, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9842718990802205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.9784062532782283, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.085754805938099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3532064232103256, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.38200330532553195, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.797291689865706, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6692646895428704, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.2218327071981863, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.1040213752422776, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.727784355363249, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2556245619643487, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7121976757733179, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.039832938476026925, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.12423282858706564, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.1417774338569666, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.699065428732823, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3632028255961183, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.601246579636746, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9880984101658752, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3002080747362884, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9842718990802205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.34428319370493, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.085754805938099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3532064232103256, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3279196768044582, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.597013337056774, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.30676408467247307, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.2218327071981863, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.1040213752422776, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3916247450615833, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2556245619643487, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7121976757733179, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.48879866874574424, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.12423282858706564, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.0377510119556943, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.699065428732823, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0725131092727107, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.601246579636746, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2145922932618998, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3002080747362884, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9842718990802205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.34428319370493, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.0362152108502642, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9662128669512728, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2196999687711432, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.797291689865706, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6692646895428704, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2408729168967665, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.5099807595792636, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.727784355363249, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2556245619643487, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.138368580845998, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.039832938476026925, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6694841736626389, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.260193615392427, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.699065428732823, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5905360784213433, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.70033793478922, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2062810945498583, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5688383288440382, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9842718990802205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.26704466800574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.023040721280787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0540423662049143, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.07712553112313547, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.797291689865706, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6692646895428704, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.316271450841391, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.398149690336131, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.727784355363249, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.09604999755205976, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.46926820318815554, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7870970064687837, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.14822927253759732, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2026394856588125, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.699065428732823, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0725131092727107, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.549303335155932, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5985357544433394, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.44695030336512853, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9842718990802205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.031868898258433, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.023040721280787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4062878117202633, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.07712553112313547, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.797291689865706, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6692646895428704, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.569782179502212, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.398149690336131, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.727784355363249, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2556245619643487, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.46926820318815554, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7870970064687837, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.27694058623057954, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2026394856588125, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.699065428732823, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0166660305170597, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.601246579636746, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9671080013876692, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.587225923229758, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9842718990802205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.34428319370493, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.6646773695408914, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0540423662049143, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.07712553112313547, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.797291689865706, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.11916215315632106, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.316271450841391, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.1040213752422776, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.727784355363249, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2556245619643487, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.24157657657347775, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7870970064687837, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.855268376538391, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.268230599095426, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.699065428732823, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6502133675415117, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.191973101590871, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9671080013876692, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3002080747362884, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9842718990802205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8490839811775028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.085754805938099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3532064232103256, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3279196768044582, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2994528058425345, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6692646895428704, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.2218327071981863, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.0139124687628613, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.0725382083889685, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.36736363943371997, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7121976757733179, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.07634730719164476, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.12423282858706564, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.1417774338569666, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.699065428732823, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0166660305170597, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.027105150270945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5985357544433394, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.44695030336512853, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9842718990802205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.34428319370493, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.023040721280787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0540423662049143, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.07712553112313547, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.425594563069168, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6692646895428704, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.316271450841391, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.5099807595792636, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.727784355363249, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2556245619643487, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.138368580845998, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.039832938476026925, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6694841736626389, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2026394856588125, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.24508922266176802, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0166660305170597, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.650376150044197, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9671080013876692, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7852903895012422, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9842718990802205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.34428319370493, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.085754805938099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.8069914519602626, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3279196768044582, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.797291689865706, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6692646895428704, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.2218327071981863, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.68868851498096, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.727784355363249, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2556245619643487, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7121976757733179, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.039832938476026925, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.12423282858706564, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.504643658641619, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.699065428732823, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6470677103753866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.98936090579698, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8062713825507601, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3002080747362884, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9842718990802205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.34428319370493, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.085754805938099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3532064232103256, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.013364762929399476, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.265246651259197, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6692646895428704, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.2218327071981863, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.1040213752422776, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3569203504868197, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2556245619643487, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.46025368193234845, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.23984387843656063, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.12423282858706564, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.246228255287626, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.574566170084018, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0166660305170597, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.601246579636746, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5985357544433394, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.44695030336512853, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9842718990802205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.031868898258433, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.409988833472215, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0540423662049143, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7483692661962151, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.02050143263019, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6692646895428704, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.316271450841391, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.398149690336131, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.727784355363249, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2556245619643487, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9882525015713988, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7870970064687837, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.27694058623057954, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2026394856588125, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.699065428732823, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0725131092727107, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.601246579636746, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2145922932618998, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5310585892323261, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9842718990802205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.34428319370493, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.023040721280787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9662128669512728, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.07712553112313547, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.5325306094416566, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6692646895428704, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.316271450841391, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.6856937989569576, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.727784355363249, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.23722690659948148, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.138368580845998, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.039832938476026925, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6694841736626389, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2026394856588125, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7337710715671643, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0166660305170597, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.5649741484370265, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5947299052192663, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3002080747362884, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9842718990802205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.9743087029494357, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.085754805938099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.082776741936863, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3279196768044582, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.797291689865706, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6692646895428704, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.569782179502212, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9275453390342483, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5994204160752377, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.21323292342952738, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.138368580845998, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.039832938476026925, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.12423282858706564, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.1417774338569666, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.699065428732823, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.1853905090339643, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5574353039907374, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2517019169124066, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7555185603342902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7494128457845728, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.1564871757561663, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6043195933945423, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7189856247636337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5557938663072443, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4702661850366696, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2995134938443096, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.10705241593114083, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9860465587957079, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.030094126552682787, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2516286137690544, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1054198207688375, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.648622104705771, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0022657142577133804, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7646651097873476, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4454785404377275, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.1853905090339643, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.636379272088109, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2517019169124066, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7555185603342902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3460723145630913, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.1564871757561663, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6043195933945423, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7189856247636337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5557938663072443, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4702661850366696, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2995134938443096, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.13631296783591848, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9862087114064639, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.030094126552682787, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2516286137690544, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.214954760372679, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.648622104705771, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0022657142577133804, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9332683102735632, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.025272544647849227, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.1853905090339643, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8476250982243927, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3644348863863254, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7555185603342902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3460723145630913, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8580480468403666, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5521951868724817, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7189856247636337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3054026284776496, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4702661850366696, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6880461398009458, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.06141978196333492, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9862087114064639, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.030094126552682787, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0695551812530844, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1054198207688375, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.648622104705771, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.0036863535191482754, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7447191609522983, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.025272544647849227, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.1853905090339643, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0472831524167017, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.710903679896728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.44497626205289253, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3460723145630913, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44262907904819543, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5521951868724817, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2895059469872816, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5557938663072443, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4702661850366696, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4978272036599155, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.08286940617287761, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5236126208173788, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.43213753620506284, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2516286137690544, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.72315189625243, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.02066345915635215, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.07508687928465693, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8093336858136524, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4454785404377275, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.20225592632316225, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0472831524167017, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3934969167739493, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7555185603342902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3460723145630913, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8580480468403666, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6043195933945423, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7189856247636337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.20207181639084437, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4702661850366696, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6880461398009458, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.06141978196333492, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9860465587957079, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.030094126552682787, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1398004008387965, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8745774614099009, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.690354375343668, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5062267746293496, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7447191609522983, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4434881075134136, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.1853905090339643, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5574353039907374, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.490609155233429, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24404166995218646, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7494128457845728, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.4395561010222244, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6043195933945423, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6674953052867085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5557938663072443, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4702661850366696, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6880461398009458, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.06141978196333492, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9860465587957079, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.030094126552682787, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2516286137690544, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1054198207688375, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.690354375343668, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0022657142577133804, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7447191609522983, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4454785404377275, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.4144634459373533, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0472831524167017, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.490609155233429, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7957965699826515, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3460723145630913, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0009914494270524, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6043195933945423, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7189856247636337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5557938663072443, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6723565060645749, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4978272036599155, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.06141978196333492, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9860465587957079, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.030094126552682787, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0974326372017078, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.543757112085844, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.648622104705771, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.37808536897642697, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.454619573673142, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4454785404377275, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.4144634459373533, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0472831524167017, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0537287417556347, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.40716462973680095, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3460723145630913, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8580480468403666, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6043195933945423, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1805440202693718, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5557938663072443, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4702661850366696, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4978272036599155, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.06141978196333492, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9860465587957079, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7222954473207541, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1398004008387965, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9218625429566114, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.648622104705771, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0022657142577133804, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7447191609522983, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4454785404377275, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.1853905090339643, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5574353039907374, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9598216182228927, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7555185603342902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0193020903076375, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.1564871757561663, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6043195933945423, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6674953052867085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5796120729312269, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4702661850366696, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6880461398009458, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.10705241593114083, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9860465587957079, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.030094126552682787, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1398004008387965, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1054198207688375, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.648622104705771, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5419246476692166, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7646651097873476, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4454785404377275, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.1853905090339643, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0472831524167017, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.490609155233429, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7555185603342902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3460723145630913, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8580480468403666, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6043195933945423, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6674953052867085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5557938663072443, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6723565060645749, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4978272036599155, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.06141978196333492, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5320841537241241, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6847134861973307, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2516286137690544, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.543757112085844, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.648622104705771, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0022657142577133804, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7447191609522983, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6644791093415393, enabled: true}
species:
  - id: 51
    best_fitness: 10
    last_improved: 71
    created: 44
    members: [9900, 9901, 9902, 9903, 9904, 9905, 9906, 9907, 9908, 9909, 9911, 9912, 9913, 9915, 9916, 9918, 9919, 9920, 9921]
    representative:
      id: 9804
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.450030114239962, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.230476575265842, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.548557664258081, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.9809381408574933, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.7413719032653154, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.0814163195202443, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.2283464344663274, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.2359892471013936, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.13135449623111123, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.9500807398124834, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.7200817542359823, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.4460914768459938, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -2.0008865601060832, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.40572320561733133, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.2516286137690544, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.4555192113565611, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.0975009956097734, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -2.8504168991035668, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 2.9155360211793484, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.4454785404377275, enabled: true}
  - id: 79
    best_fitness: 10
    last_improved: 92
    created: 67
    members: [9923, 9924, 9925, 9926, 9927, 9928, 9929, 9930, 9931, 9932, 9933, 9934, 9935, 9936, 9937, 9938, 9939, 9940, 9941]
    representative:
      id: 9811
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.6566181393031085, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.9336489338527025, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.09285547036552, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.6055325557584887, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.7239337250621283, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.2928707246763902, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.2321480022346678, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.5316656738153314, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.24215563057249345, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.2387128272179655, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.1784366044325185, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.7435982216821682, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -3.0981163128336093, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 4.214469859435725, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.5373907290514905, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.4869633458202056, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.6184278010722917, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.4043448486485786, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.2057490846282759, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.529358922615462, enabled: true}
  - id: 92
    best_fitness: 10
    last_improved: 83
    created: 75
    members: [9942, 9947, 9956]
    representative:
      id: 9826
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.6166578012380124, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 5.572852968485862, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.6021125335718773, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.7864043527380337, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.1414004466882668, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.7692244710229885, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.8129838879165786, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.9506624941856523, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.7890174627013498, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.089564144809906, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.6692646895428704, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.4266619267109328, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.3047809351775714, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.8401288410100285, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.7703537209917455, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.1462969239051397, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.011633596947213665, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -2.0424740453448864, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.6549424421985302, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.6585713887608724, enabled: true}
  - id: 112
    best_fitness: 10
    last_improved: 89
    created: 89
    members: [9943, 9944, 9945, 9946, 9948, 9949, 9950, 9951, 9952, 9953, 9954, 9955, 9957, 9958, 9959, 9960, 9961]
    representative:
      id: 9840
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.8134707527763446, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.24303815356438047, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -3.380168711906415, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.7948297383067326, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.9297674759381096, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.09553170213667878, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.9067109419313013, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.8956168968231946, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.5060175689945497, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.9542530190694145, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.8360620824540135, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.277230135531799, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.0604104286477383, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.6183522032969366, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.8234320608523026, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.4201317121688249, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.12833994273307492, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -2.250859521353078, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.2929223067927358, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.2720216217687847, enabled: true}
  - id: 116
    best_fitness: 9.806305519058373
    last_improved: 97
    created: 92
    members: [9962, 9963, 9964, 9965, 9966, 9967, 9968, 9969, 9970, 9971, 9972, 9973, 9974]
    representative:
      id: 9851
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
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.0166660305170597, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.418445356658251, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -3.2292148750705767, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.3002080747362884, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.02943737068687624, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.22589166344321443, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 2.747660949891179, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.1984025263088829, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.352064047437408, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.7146154839986003, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.7165481414867068, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.1077623349688808, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.8140899713054948, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.8023554898656224, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.1438454196335073, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.05106374397213681, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.09209711172605288, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -2.0087796625293604, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.5811625161113335, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.3350307891622766, enabled: true}
  - id: 118
    best_fitness: 10
    last_improved: 95
    created: 93
    members: [9975, 9976, 9977, 9978, 9979, 9980, 9981, 9982, 9984, 9985, 9986, 9987, 9988, 9989]
    representative:
      id: 9868
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.0166660305170597, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 5.601246579636746, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.5985357544433394, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.44695030336512853, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.9842718990802205, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -3.031868898258433, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 3.023040721280787, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.0540423662049143, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.07712553112313547, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.797291689865706, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.6692646895428704, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.316271450841391, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.398149690336131, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.727784355363249, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.2556245619643487, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.46926820318815554, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.7870970064687837, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.27694058623057954, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.2026394856588125, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.699065428732823, enabled: true}
  - id: 124
    best_fitness: 6.378048138458332
    last_improved: 98
    created: 97
    members: [9910, 9914, 9917, 9922, 9990, 9991, 9992, 9993, 9994, 9995, 9996, 9997, 9998, 9999]
    representative:
      id: 9883
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 3.1853905090339643, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.0472831524167017, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -3.163795980024685, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.7555185603342902, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.3460723145630913, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.8580480468403666, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.5925140202432688, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.7189856247636337, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.5557938663072443, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.24896824275561, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.6880461398009458, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.06141978196333492, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.9860465587957079, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.030094126552682787, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.2516286137690544, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.1054198207688375, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.648622104705771, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.6452003205024318, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.251745828878091, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.4454785404377275, enabled: true}
  - id: 127
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9983]
    representative:
      id: 9983
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.6502133675415117, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.191973101590871, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.9671080013876692, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.3002080747362884, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.9842718990802205, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.8490839811775028, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 2.085754805938099, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.3532064232103256, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.3279196768044582, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.2994528058425345, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.6692646895428704, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.2218327071981863, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -2.0139124687628613, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 3.0725382083889685, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.36736363943371997, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.7121976757733179, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.07634730719164476, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.12423282858706564, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 2.1417774338569666, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.699065428732823, enabled: true}
champion:
  fitness: 10
  generation: 2
  genome:
    id: 288
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7450285932325629, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.29810246176020216, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.38289805491703466, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6727929784595734, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.39743810834447935, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6992993026017628, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.22892646277614234, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6755941919183182, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.882514416299851, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.44071864556407636, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.10139845274902348, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.475931281111238, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3298627397698392, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8105354071549479, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.06925076173372435, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3424792703837971, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41443566564385725, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6026628163810188, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6894951991928151, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1462340032552656, enabled: true}
history:
  - [0, 0.021009251541871433, 0.0002911567176472695, 0.0021909050531427996, 0, 41, 3, 6, 20, 0]
  - [1, 9.943448128752902, 0.2287558987215355, 1.2915380137702706, 0, 196, 5, 6, 20, 0]
  - [2, 10, 0.7537793596050862, 2.2115171208125157, 0, 288, 5, 6, 20.01, 0.01]
  - [3, 10, 0.7386296532822566, 1.7882560479354248, 0, 300, 4, 6, 20, 0]
  - [4, 10, 0.9476517991292471, 2.1506811665437717, 0, 400, 4, 6, 20, 0]
  - [5, 10, 0.5883332066704768, 1.834756632668093, 0, 518, 4, 6, 20, 0]
  - [6, 10, 1.50120477164516, 2.832585927290656, 0, 621, 4, 6, 20, 0]
  - [7, 10, 1.2564767385868498, 2.348745980652442, 0, 747, 3, 6, 20, 0]
  - [8, 10, 1.3050615181647345, 2.182203714809384, 0, 868, 3, 6, 20, 0]
  - [9, 10, 1.6702863099514564, 2.3999908305264412, 0, 948, 3, 6, 20, 0]
  - [10, 10, 1.0574770659435186, 1.9374371507837582, 0, 1063, 3, 6, 20, 0]
  - [11, 10, 1.222208613748541, 1.983580465315625, 0, 1166, 3, 6, 20, 0]
  - [12, 10, 1.273427985795787, 2.413756426651987, 0, 1252, 4, 6, 20, 0]
  - [13, 10, 1.2411218246838909, 2.397844372345745, 0, 1327, 5, 6, 20, 0]
  - [14, 10, 0.8912899341417677, 2.1314259228493206, 0, 1425, 5, 6, 20, 0]
  - [15, 10, 1.3194902710517362, 2.2460089568352015, 0, 1500, 7, 6, 20, 0]
  - [16, 10, 1.185693728614006, 2.23074549592126, 0, 1604, 4, 6, 20, 0]
  - [17, 10, 1.3826044477891692, 2.337713852022561, 0, 1751, 6, 6, 20, 0]
  - [18, 10, 1.2824714931694914, 2.35612239569281, 0, 1800, 6, 6, 20, 0]
  - [19, 10, 1.3538861964313569, 2.4684893210163343, 0, 1900, 8, 6, 20.01, 0.01]
  - [20, 10, 1.338752465762623, 2.2797820878218213, 0, 2000, 7, 6, 20.01, 0.01]
  - [21, 10, 1.6571965283421548, 2.6202267098031835, 0, 2100, 7, 6, 20, 0]
  - [22, 10, 1.6379744525431383, 2.685867422724036, 0, 2200, 8, 6, 20, 0]
  - [23, 10, 1.6041861907262884, 2.5898588906930495, 0, 2300, 6, 6, 20, 0]
  - [24, 10, 1.762548400821561, 2.719546843705372, 0, 2400, 7, 6, 20, 0]
  - [25, 10, 1.8038149926821774, 2.7807097295169036, 0, 2500, 6, 6, 20, 0]
  - [26, 10, 2.1888708929825778, 2.990037999218603, 0, 2600, 7, 6, 20, 0]
  - [27, 10, 1.9287858456008522, 2.885694959354938, 0, 2700, 9, 6, 20, 0]
  - [28, 10, 1.4862941334906743, 2.6581208404788796, 0, 2818, 8, 6, 20, 0]
  - [29, 10, 1.6447367826616608, 2.7464222173668653, 0, 2900, 8, 6, 20, 0]
  - [30, 10, 1.617946410707617, 2.5365095276960354, 0, 3000, 6, 6, 20, 0]
  - [31, 10, 1.2654517978171587, 2.213178686783652, 0, 3100, 8, 6, 20, 0]
  - [32, 10, 1.399401886689142, 2.2881217384474226, 0, 3200, 7, 6, 20, 0]
  - [33, 10, 1.253708531005714, 2.2614797221085507, 0, 3300, 9, 6, 20, 0]
  - [34, 10, 1.081865621909175, 2.0847540427311055, 0, 3400, 11, 6, 20, 0]
  - [35, 10, 1.6944142928599684, 2.4859440013718888, 0, 3500, 10, 6, 20, 0]
  - [36, 10, 1.6263885656578285, 2.730314584717197, 0, 3600, 9, 6, 20, 0]
  - [37, 10, 2.225242490694407, 3.146198128710574, 0, 3700, 11, 6, 20, 0]
  - [38, 10, 2.139048596438098, 3.1653033988655825, 0, 3800, 12, 6, 20, 0]
  - [39, 10, 1.5172918373646604, 2.6973371168143094, 0, 3900, 10, 6, 20, 0]
  - [40, 10, 1.7950519536244363, 2.9474984150664993, 0, 4000, 9, 6, 20, 0]
  - [41, 10, 2.2306590500371546, 3.028849581553672, 0, 4100, 9, 6, 20, 0]
  - [42, 10, 2.200102232438465, 3.1446296570313836, 0, 4200, 7, 6, 20, 0]
  - [43, 10, 2.2156809204607484, 3.1564280266973253, 0, 4300, 6, 6, 20, 0]
  - [44, 10, 2.0051994788174934, 2.919320666910309, 0, 4400, 7, 6, 20, 0]
  - [45, 10, 2.00616438362963, 2.898806235683267, 0, 4500, 8, 6, 20, 0]
  - [46, 10, 2.29763809061908, 3.1611718350037448, 0, 4600, 8, 6, 20.01, 0.01]
  - [47, 10, 2.224856473037808, 3.227618322632743, 0, 4700, 7, 6, 20, 0]
  - [48, 10, 2.500395041051668, 3.2741771583967276, 0, 4800, 8, 6, 20, 0]
  - [49, 10, 2.3161892268616753, 3.2581563738161323, 0, 4900, 9, 6, 20, 0]
  - [50, 10, 2.2389024261623063, 3.3182733699522537, 0, 5000, 8, 6, 20.01, 0.01]
  - [51, 10, 2.5440382557214316, 3.439296082602745, 0, 5100, 11, 6, 20, 0]
  - [52, 10, 2.54718651946937, 3.3000439936768684, 0, 5200, 9, 6, 20.01, 0.01]
  - [53, 10, 2.2940344533616366, 3.3514202671323137, 0, 5300, 8, 6, 19.99, 0.01]
  - [54, 10, 2.959351655498606, 3.3017697647544626, 0, 5400, 8, 6, 19.95, 0.01]
  - [55, 10, 2.593555990027921, 3.4200726942227426, 0, 5500, 7, 6, 19.96, 0.01]
  - [56, 10, 1.8002278848142366, 2.8842871564560597, 0, 5600, 8, 6, 19.96, 0]
  - [57, 10, 1.8424964538763127, 2.6938876161840515, 0, 5700, 10, 6, 20, 0]
  - [58, 10, 2.031456468586949, 3.0637202575595373, 0, 5800, 9, 6, 20, 0]
  - [59, 10, 2.046152720738914, 2.8782737954979507, 0, 5900, 7, 6, 20, 0]
  - [60, 10, 2.289848912071192, 3.0416313885546424, 0, 6000, 7, 6, 20, 0]
  - [61, 10, 2.2311076044069735, 3.1046037460781615, 0, 6100, 9, 6, 20, 0]
  - [62, 10, 2.892323538541832, 3.2659598473415077, 0, 6200, 7, 6, 20, 0]
  - [63, 10, 2.4662052345141974, 3.1976752320026955, 0, 6300, 8, 6, 20, 0]
  - [64, 10, 2.2981865410745685, 2.98820309917118, 0, 6400, 7, 6, 20.01, 0.01]
  - [65, 10, 2.2381916778931763, 2.9780602667864966, 0, 6500, 6, 6, 20, 0]
  - [66, 10, 2.014084012477274, 3.054517634944488, 0, 6600, 6, 6, 20, 0]
  - [67, 10, 1.676711714551119, 2.647130548995839, 0, 6700, 7, 6, 20, 0]
  - [68, 10, 2.050058360340968, 2.793330326661978, 0, 6800, 8, 6, 20, 0]
  - [69, 10, 1.7179083479449622, 2.585143427784971, 0, 6900, 9, 6, 20, 0]
  - [70, 10, 1.793377708899142, 2.9121698299981653, 0, 7000, 11, 6, 20, 0]
  - [71, 10, 1.8825868295739536, 2.7329143053279914, 0, 7100, 10, 6, 20.01, 0.01]
  - [72, 10, 1.9851380966300838, 2.8023624244225998, 0, 7200, 9, 6, 20, 0]
  - [73, 10, 1.7931288290869076, 2.68485491816534, 0, 7300, 11, 6, 20, 0]
  - [74, 10, 2.374485079557852, 3.031520772470572, 0, 7400, 9, 6, 20, 0]
  - [75, 10, 2.0001853055261423, 2.5621067745740254, 0, 7500, 11, 6, 20, 0]
  - [76, 10, 1.8774777101269295, 2.689577484510535, 0, 7600, 12, 6, 20, 0]
  - [77, 10, 2.3251031599478025, 3.030371173176633, 0, 7700, 14, 6, 20, 0]
  - [78, 10, 1.8405528460955467, 2.7794128336129025, 0, 7808, 12, 6, 20, 0]
  - [79, 10, 1.7041065463464602, 2.9005182019382736, 0, 7900, 10, 6, 20, 0]
  - [80, 10, 1.7777772608386326, 2.7339125640647297, 0, 8000, 10, 6, 20, 0]
  - [81, 10, 1.896404553033722, 2.638099244446583, 0, 8100, 7, 6, 20, 0]
  - [82, 10, 1.3677990668787743, 2.503733770900151, 0, 8200, 7, 6, 20, 0]
  - [83, 10, 1.6910525700468495, 2.6128951953838895, 0, 8300, 8, 6, 20, 0]
  - [84, 10, 1.9479725231401417, 2.9578599401499086, 0, 8400, 7, 6, 20, 0]
  - [85, 10, 1.687336803825059, 2.8836270048152763, 0, 8500, 10, 6, 20, 0]
  - [86, 10, 1.4544740109579462, 2.721331382149239, 0, 8600, 6, 6, 20, 0]
  - [87, 10, 1.6244318902298167, 2.8136739567806632, 0, 8700, 9, 6, 20, 0]
  - [88, 10, 1.5995478268708365, 2.9292509251227314, 0, 8800, 9, 6, 20, 0]
  - [89, 10, 2.2313547668863336, 3.17701183481786, 0, 8900, 10, 6, 20, 0]
  - [90, 10, 2.323324510182253, 3.331861997871919, 0, 9000, 9, 6, 20, 0]
  - [91, 10, 2.281318283732434, 3.2820242138966864, 0, 9100, 9, 6, 20, 0]
  - [92, 10, 1.7809319790444211, 2.8932879074847464, 0, 9200, 10, 6, 20, 0]
  - [93, 10, 2.092025271885083, 3.0553877536601064, 0, 9300, 13, 6, 20, 0]
  - [94, 10, 1.9403888632307373, 3.0814008986122827, 0, 9400, 10, 6, 20, 0]
  - [95, 10, 1.9545790461832349, 3.1803948141211573, 0, 9500, 8, 6, 20, 0]
  - [96, 10, 1.722824404759045, 2.900407000030444, 0, 9600, 7, 6, 20, 0]
  - [97, 10, 1.702238287772363, 2.911009589870787, 0, 9700, 8, 6, 20, 0]
  - [98, 10, 1.9716714916532474, 2.911998385112873, 0, 9800, 8, 6, 20, 0]
# checksum fnv1a64 2badf0fbd15e03aa
