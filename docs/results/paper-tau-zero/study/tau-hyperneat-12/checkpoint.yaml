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

rng: 15224227904733155209 11017690412204963234 18250439863427046348 16250193754880932944 14097205831513674631 6745033331945192426 14109471201213174055 7245146705048707762 4488628281978125139 98985105460401026 15782522591284563731 17224025970640292072 7252159186160283634 342883761778219310 3110214265597501177 10940449932703751968 12051657598652313290 4874787316502216446 9199518339082168109 10264834133967817393 18210156124943237946 296610545789725220 11801320491793110056 7255773434298064591 12406804725037358395 15279134282180333134 16143724430532680147 8032182017135435075 17241153284577931281 15026965064862300578 12627592424995919688 13503486544136101137 13658499620774835412 4263805055317639079 6812012569040271059 11165617058437230860 10597967544397590677 14771806962144613649 11020717832255504512 1009499060866631617 4580918247072641379 11680615599515688157 11062509228994129817 329245519145418991 7534070982316267655 13087206073356088226 17667757183826020748 4610375020856044829 5642062415634949707 11513658486792134582 17968005795492777422 11972913023089561928 1762157372694840735 3131064412175756765 7581697499419095169 1423202296181790346 2804969617402884499 18209060811481997413 10878336630768660108 3712013771080257967 11665840331538493290 17021075707668358893 2550561980821447256 14166145094201787601 1019192004657544607 8622371998995716965 7088412630729103549 17818423184190630658 14786750593347260656 15924717883723755673 5850498180101515673 12566707075990815021 5414322582514594134 5111651487830719362 863972699277042535 9131553329781876608 7880388165079535457 9533505119094487077 5136225944345692095 13275490427457399965 13848825077412654903 9925818145615283209 777732037054265260 15383887618097181175 10313386168988086753 7209764226980264626 4326552029689452918 9964337247296829330 15976816236014027832 10745297910889554630 14547095287002436451 3319829546913080687 5012111120232165350 3729525353346489685 11725950232156017545 1628794189273786090 4801597341601454884 13380013586033256990 3840522235327704498 4506512829620230318 11990765224993030494 11748583949304759084 230563058527134587 17101889127722262554 2240177370610456470 13786824789695573131 16058647422782785941 179353165399514803 4618715451165182902 13067261556256395929 8115685265624174785 11935464300366739128 5065347185897273716 12312798063197412857 4048586110810054913 5706776050839254753 16154923857046999810 10733839096787090089 14808945203452551132 1279665846169676744 16754995420831919486 5012049425325692659 2072793222949907529 1167318827083354634 14335316276063363745 1566506121398938805 15768973783314682052 545448221545389906 8386530829326018663 15297376205801891399 15944720852001455147 5499865799881430732 12623518931209988716 11292554155395630931 11984523351493630577 5614161654269322726 10498399633956977511 16243505163553859325 3561500298479363006 5487003957759884886 8920989572410412830 5096838784729271671 10855152169405456182 6176080183273257397 15271807460805589170 4647640826092325555 13072371327367310506 7053071273634689972 12031663031583468080 9040305890115383888 5666877949985205660 18055510569687390796 13278620537535583027 8132244364347787269 1904470055389876462 13955505393738469160 13405492267433033007 6083714152850597639 2570114082649208157 15259220725010638457 3773106208069423918 15044828546916689518 10343667338379463639 2443457487780486203 11200536068025146081 3223192463515179949 9888796877981484597 3685543714282878554 16767409510952783366 16944042740674684347 4475730312423181520 2775899266583951582 2925630313056573259 12085743246087866317 4276311798611062566 569122821357419483 4331844522029950666 4140888624084063556 1028159111185082146 6878539888384505468 10486254446290738321 10463158657377900240 258325929732875074 3227784809205780313 7072183592940220581 11900359320085008048 10022800803436381074 12186541161399941033 12127375693851226262 11649726609261289015 6475496883817682811 13879891343083088421 7694802108987203102 15959589441603254258 8546505264655238364 9710445630664187947 7759428931720350700 16933637088714414222 4054606281701460597 7034851031762441760 9681465441068155776 16350749695308279267 11542796658195877703 16788434228408235904 5267318349147951535 13651672243046807736 17842518327279070672 7989400285910619962 4948363328261272895 15861575257195721096 8489326504393137466 17124477399799269231 15418656251066690680 5483753346508029484 3559100467626965231 11566174213632829469 17338333767126607088 12683905085888479754 14294445637428101174 1271237911129632233 11277308782464001491 7193465062952495615 16203615228627770854 12281368515326725695 6333959952038603383 17719287288689092058 10535230495973404367 3408245221175668581 5965230902761366554 18322896614729587677 10908884861892793638 9463804054445823216 14172418814978026771 15949338884593916614 15618765400536229813 11560601214299992469 4133960361301366693 7262573707050067646 6762514891347651564 4624151362981310452 15139730397580536884 8857583646255076192 6521948687708456231 15872038989977761124 16256471407115645681 1097972759845527243 17172123054943386637 12909031704819042785 11528943053644566454 3161507655487512572 3474044354373382956 675361206486919838 275638385289145838 12228665578128926420 11394495213586417241 6000490497556113856 17685272388915783640 17375792422939599553 1451004234916323023 11000607884000753774 11597564085391769059 4709796395430949651 14459444125237231001 8963455973662897817 2090230436474631107 10347032254638977963 12536437165074969757 13257989648761124755 9943948484778058573 9838832780867255249 7850966047733397435 2312496556350427179 8048813852549875621 11659164607284651748 9120114840769264666 10700146854584320206 12890348555641037389 12160640715748119142 702610149012759202 16842099145262188470 8752515481016171297 9864154200054741363 9877515555018885651 8045206698772442712 7364679101881966959 11480043171551059574 4475965815193083360 3922383991370168152 12943479224742059427 8845310442291260782 3291601402177956297 12096233629276511021 16486332031391422272 11032912884435925347 9363445054169688262 10728417712792963814 16700009477857947221 392174482297335486 16972274838788347714 1625729510254673328 6450703563253334203 9652008206482784464 4661789455076914914 13858782058534069817 4976725413680159375 796805439945238367 13941820360643199363 112427417431725000 16462795733617942947 7058353070567331316 4032754672625105732 1202453631143022853 209
next_genome_id: 10100
next_species_id: 143
threshold: 6
innovations:
  next_node: 18
  next_innovation: 38
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 12, 26], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 11, 24], [1, 14, 30], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 10, 22], [2, 13, 28], [2, 15, 32], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 9, 20], [3, 16, 34], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 17, 36], [9, 7, 21], [10, 6, 23], [11, 7, 25], [12, 6, 27], [13, 7, 29], [14, 5, 31], [15, 8, 33], [16, 6, 35], [17, 6, 37]]
  splits: [[0, 6, 12], [1, 5, 14], [1, 7, 11], [2, 6, 10], [2, 7, 13], [2, 8, 15], [3, 6, 16], [3, 7, 9], [4, 6, 17]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8999651129319113, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.42607021208092904, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7036598209381648, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5845618939057315, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6331853945083237, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.45212237194312005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.6123846412424054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.4713725222001726, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.935611736891233, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.009952231551247331, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.484993088172387, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3734818115813764, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7138408477899997, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.432684306864239, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.05325649277947863, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.6323880943450104, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8303192630234695, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.45937084228352604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.474873852134639, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0693524711862223, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8999651129319113, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.42607021208092904, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7036598209381648, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5845618939057315, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6331853945083237, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.45212237194312005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.6123846412424054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.4713725222001726, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.032500344834418, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.009952231551247331, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.484993088172387, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3734818115813764, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7138408477899997, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9680140428951924, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.05325649277947863, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.6323880943450104, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.673532847208587, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.45937084228352604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.474873852134639, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.1287782377605327, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8999651129319113, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1979812083309906, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7036598209381648, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5845618939057315, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6331853945083237, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7340206482956743, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.6123846412424054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.4713725222001726, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.935611736891233, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.009952231551247331, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.484993088172387, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3734818115813764, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0629925895397319, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.432684306864239, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.05325649277947863, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.6323880943450104, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8303192630234695, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5102529994474632, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.474873852134639, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0693524711862223, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8999651129319113, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.42607021208092904, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7036598209381648, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5845618939057315, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6331853945083237, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4994692814647489, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.6123846412424054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.4713725222001726, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.935611736891233, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.009952231551247331, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.629579683309742, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3933275639860192, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7138408477899997, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.432684306864239, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.017270656442375687, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.23639702568566912, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4274829143814718, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.45937084228352604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.283875411650862, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9566430013824363, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8999651129319113, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.42607021208092904, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.69173145351044, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.23951604784466135, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6379506116280613, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.45212237194312005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4775042622616088, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.609389284496386, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3071772835773685, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9025888643217139, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1680192244240049, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3933275639860192, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7138408477899997, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1370346369476994, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.0964070835588483, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.23639702568566912, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9942555971341761, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.45937084228352604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.6640898556641095, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.484727191840561, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0581196658995788, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.29766388318836223, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1747161971550137, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5394821684228446, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.02505448006962574, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8679118055887314, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.22453866782997522, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.982970942799041, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6634312333854622, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.42254309195424333, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1680192244240049, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8225347794487751, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7138408477899997, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7889330084634225, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.47944761905771405, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1769705784657558, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7531956674193996, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.45937084228352604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.283875411650862, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0544758117091695, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8999651129319113, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.42607021208092904, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5783965932062043, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5845618939057315, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.13190281975258128, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.02823974744826957, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3247993112525879, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.4713725222001726, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3071772835773685, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.42254309195424333, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1680192244240049, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3933275639860192, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7138408477899997, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.432684306864239, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.05325649277947863, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.6323880943450104, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.477379322251552, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.45937084228352604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.474873852134639, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0544758117091695, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0731906700893038, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.42607021208092904, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3919685531403547, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5845618939057315, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6331853945083237, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.45212237194312005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.6123846412424054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.4713725222001726, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2368399325452648, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.009952231551247331, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.484993088172387, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3933275639860192, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7138408477899997, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.868737377052178, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.20168890351383872, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.315639093746929, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8303192630234695, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.45937084228352604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.283875411650862, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6455363042352713, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4947517501874958, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.42607021208092904, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.69173145351044, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11614574852127413, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.13190281975258128, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.45212237194312005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5735665734535698, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.4713725222001726, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3071772835773685, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.42254309195424333, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1680192244240049, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.21426222685275964, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2952838613365686, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.432684306864239, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.20168890351383872, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.23639702568566912, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.188062984750603, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8202364602059757, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.283875411650862, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0544758117091695, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8999651129319113, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8779773778355602, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.69173145351044, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5845618939057315, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2007189927996127, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.45212237194312005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.6123846412424054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.519246731330097, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1806395974172057, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.24395899008067148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1680192244240049, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.10728602025272682, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5253272931271762, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.273945020978833, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.20168890351383872, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.032753428714075605, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.448112156851277, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.45937084228352604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.474873852134639, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0693524711862223, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8999651129319113, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5088989216146702, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.69173145351044, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.42235703720341977, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.13190281975258128, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.45212237194312005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4775042622616088, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.4713725222001726, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4095019704807428, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.42254309195424333, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1680192244240049, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3734818115813764, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7138408477899997, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.060723032174574, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.05325649277947863, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.937939614103942, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7531956674193996, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.45937084228352604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.283875411650862, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0544758117091695, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8999651129319113, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.42607021208092904, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.69173145351044, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.09953499728885735, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.13190281975258128, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.45212237194312005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4775042622616088, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.4713725222001726, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3071772835773685, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2025955192177968, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1680192244240049, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3933275639860192, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.6318108771771533, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.432684306864239, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.20168890351383872, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.23639702568566912, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6950491724305694, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3224438987637775, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.73372601155927, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0544758117091695, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8999651129319113, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.42607021208092904, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7036598209381648, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5845618939057315, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6331853945083237, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7914284735900605, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.6123846412424054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7803389141404358, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.935611736891233, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.009952231551247331, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.484993088172387, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3734818115813764, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7138408477899997, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2421263887099041, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.05325649277947863, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.23001326394584, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.14461383958439344, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.02479628536823908, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.879896183301368, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0693524711862223, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8999651129319113, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.42607021208092904, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7036598209381648, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.010550778756316714, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.13190281975258128, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.180621307279427, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.6123846412424054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.4713725222001726, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.275477994323621, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2894396668437547, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7030256944540634, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3734818115813764, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7138408477899997, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.432684306864239, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.20168890351383872, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.23639702568566912, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8303192630234695, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8370829765542227, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.474873852134639, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0544758117091695, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8999651129319113, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0983862055436045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7036598209381648, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5845618939057315, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9160772018849868, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.45212237194312005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3785216557240877, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.4713725222001726, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.935611736891233, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.009952231551247331, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.484993088172387, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3933275639860192, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1348488981547646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.432684306864239, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.20168890351383872, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.23639702568566912, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7531956674193996, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.45937084228352604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.283875411650862, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0544758117091695, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8999651129319113, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.42607021208092904, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7036598209381648, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7993974954431731, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6331853945083237, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.059562380274009286, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4098586290327998, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.4713725222001726, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.935611736891233, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.009952231551247331, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1680192244240049, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3734818115813764, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7138408477899997, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.0699957861785094, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.20168890351383872, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6626107546025943, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8303192630234695, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5565117002846935, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.283875411650862, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.866457629097416, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6295070369576676, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06212992276046911, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.798823189934291, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1153467402828596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0351138710022239, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8385751967700574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.42822576125325607, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0749721824628775, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5322468019511379, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.013044800019856848, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3137308404368706, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5785834490145555, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4022884865263003, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8564789339610481, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.0658830845365134, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4149283102440644, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.183406892049582, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8711103871956787, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.7612020154657086, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7527102115216773, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6295070369576676, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.10986250676135059, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.511089741636804, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1153467402828596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0351138710022239, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4268986248798559, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.42822576125325607, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0749721824628775, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13189417186035618, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.588768224589654, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4554385112267832, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9111479353946199, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4022884865263003, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8564789339610481, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.0658830845365134, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4149283102440644, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5975610442295691, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5968648562842794, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.7612020154657086, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9862443170447945, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6295070369576676, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06212992276046911, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.882350029132092, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1153467402828596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0351138710022239, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8385751967700574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.42822576125325607, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1400691964948455, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7265241077701806, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8925893583510491, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0840363941021127, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7144051950724216, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.095368649816386, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8564789339610481, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.0724313309020427, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9414117005544975, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.183406892049582, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8711103871956787, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.616019503171835, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7527102115216773, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6295070369576676, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06212992276046911, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.798823189934291, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1153467402828596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0351138710022239, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7626433520529374, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.36410599152121326, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0848934885062584, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6688209143137193, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.43246252467893725, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3137308404368706, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5785834490145555, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7845917694772755, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8564789339610481, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.0658830845365134, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4149283102440644, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.183406892049582, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8711103871956787, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.7612020154657086, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7527102115216773, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6295070369576676, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.12307770573289195, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.626657939278202, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1153467402828596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0351138710022239, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4268986248798559, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.42822576125325607, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0749721824628775, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.038758824089559274, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.013044800019856848, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3137308404368706, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5785834490145555, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4022884865263003, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8564789339610481, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.0658830845365134, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4149283102440644, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.183406892049582, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8711103871956787, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.7612020154657086, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.0825054170627757, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6295070369576676, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06212992276046911, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.798823189934291, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1153467402828596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0351138710022239, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0907596366439232, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.42822576125325607, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0749721824628775, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5322468019511379, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6268059802531336, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3137308404368706, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0135896303476737, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4022884865263003, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8564789339610481, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.0658830845365134, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.1907871130144834, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.183406892049582, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8711103871956787, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.7612020154657086, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7527102115216773, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6295070369576676, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06212992276046911, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.798823189934291, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2565224637025447, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0351138710022239, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44032606332010804, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.42822576125325607, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0749721824628775, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5322468019511379, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1417523433342402, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7137054907252776, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3818878405373902, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8064950950173227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8564789339610481, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.0658830845365134, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.748231678936385, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.183406892049582, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5148451121409832, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.7612020154657086, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9862443170447945, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6948857629045404, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1258170555086744, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6377395264680628, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7275641581555042, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0351138710022239, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3471924768489885, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.03721788326666381, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5715126263500339, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5322468019511379, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5207554051528833, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3417907196187509, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5785834490145555, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.338701366703852, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8564789339610481, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.0724313309020427, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0419993631390576, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.183406892049582, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8711103871956787, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.7612020154657086, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.707616174098284, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.065030045600489, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0909328428458518, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.798823189934291, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1153467402828596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0351138710022239, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8385751967700574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.42822576125325607, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0330863852629881, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.750633440920393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5207554051528833, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3560470050300377, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5785834490145555, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.095368649816386, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8564789339610481, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.0724313309020427, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4149283102440644, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0027045888881556, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.62072783894404, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.7612020154657086, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3311140041995209, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6295070369576676, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06212992276046911, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.45951595698882963, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1153467402828596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0351138710022239, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8256840963785209, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5438466721559289, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0749721824628775, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20846660471551037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.013044800019856848, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4554385112267832, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3749181879267808, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4022884865263003, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7197856579297965, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9909945138780072, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4149283102440644, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.183406892049582, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5148451121409832, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.062252259556012, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.216648460626468, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2605387313401248, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06212992276046911, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.798823189934291, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1153467402828596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0351138710022239, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8385751967700574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.42822576125325607, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0330863852629881, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.652579833388265, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5207554051528833, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5740145263137164, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5785834490145555, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.20450324920732355, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8564789339610481, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.0724313309020427, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4149283102440644, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.183406892049582, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8711103871956787, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.769763332358294, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7527102115216773, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6295070369576676, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06212992276046911, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.798823189934291, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2149936664888563, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.160824030712499, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8393405357742421, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.42822576125325607, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0330863852629881, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.652579833388265, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.34151796148028746, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0840363941021127, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.46532368831732956, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.870078441352345, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8564789339610481, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.35470043916290006, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.0030790736573776, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2319030063774867, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0851182272712507, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.7612020154657086, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7527102115216773, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6295070369576676, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06212992276046911, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8671395173831065, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1153467402828596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4291847570283553, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2842723354170746, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.42822576125325607, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0749721824628775, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.652579833388265, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5207554051528833, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0840363941021127, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5785834490145555, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.095368649816386, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8564789339610481, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2617479658574602, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4149283102440644, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.183406892049582, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8711103871956787, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.7612020154657086, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7527102115216773, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8064818223592154, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06212992276046911, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.798823189934291, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1153467402828596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0351138710022239, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4268986248798559, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.42822576125325607, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0749721824628775, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13189417186035618, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.013044800019856848, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3137308404368706, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.346142265367527, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4022884865263003, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8564789339610481, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.0658830845365134, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4149283102440644, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.29762673578639287, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8711103871956787, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.992262749756429, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9917239605830224, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6295070369576676, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.15451006514726126, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.798823189934291, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1153467402828596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.176693958424365, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4401328307991758, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.42822576125325607, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0146607971052894, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4872995210808154, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.013044800019856848, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0840363941021127, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5785834490145555, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4022884865263003, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8564789339610481, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.46708757862083106, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4149283102440644, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8802310758827117, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8711103871956787, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.7612020154657086, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7527102115216773, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6295070369576676, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06212992276046911, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.798823189934291, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2608748252520825, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04787940196516005, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8385751967700574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.42822576125325607, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0749721824628775, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.652579833388265, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5207554051528833, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8023921455955542, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.46911319317310357, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4022884865263003, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0915808298389322, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.0658830845365134, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4149283102440644, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.183406892049582, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8711103871956787, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.723144757186194, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7527102115216773, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6295070369576676, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06212992276046911, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7653712530395738, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1153467402828596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.958472133478399, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8385751967700574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.42822576125325607, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0330863852629881, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4329626377787443, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5207554051528833, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0840363941021127, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5785834490145555, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4022884865263003, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8564789339610481, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.0658830845365134, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8663628808999002, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.183406892049582, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.415756376754607, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.7612020154657086, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7527102115216773, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6295070369576676, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06212992276046911, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.798823189934291, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1153467402828596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9276643302974577, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8385751967700574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.42822576125325607, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0749721824628775, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13107300504505048, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.013044800019856848, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3137308404368706, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5785834490145555, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4022884865263003, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8564789339610481, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.42782395624229774, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.15868060292054897, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.183406892049582, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8711103871956787, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.7612020154657086, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7527102115216773, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.018094841265409, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06212992276046911, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.054688174100874, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6297718323220609, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.528840736431182, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8385751967700574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.42822576125325607, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0749721824628775, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5322468019511379, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.013044800019856848, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3137308404368706, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5785834490145555, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4022884865263003, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8564789339610481, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.0658830845365134, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4149283102440644, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9566654840549815, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0697366926016938, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.7612020154657086, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7527102115216773, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6295070369576676, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.10986250676135059, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.362616478677774, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1153467402828596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0351138710022239, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5871624455363262, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.42822576125325607, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0749721824628775, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13189417186035618, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5385564471941163, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4554385112267832, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3749181879267808, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4022884865263003, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.314925295423583, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.804576799705008, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4149283102440644, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.18518544141412907, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0555897877988456, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.7612020154657086, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9862443170447945, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7991835388520532, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.10986250676135059, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.798823189934291, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1153467402828596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0351138710022239, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8348160041882542, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.42822576125325607, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7324634581492058, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5322468019511379, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.013044800019856848, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4554385112267832, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3749181879267808, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.3077517924024074, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2591223025966325, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.37596346605323316, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4149283102440644, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7119624878639863, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1338621092353485, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.0999258049255056, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9862443170447945, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6295070369576676, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.10986250676135059, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.798823189934291, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6700832490674014, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7074049305303178, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.24059976301330632, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.42822576125325607, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1469065114517836, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.38840751689540615, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.013044800019856848, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5300616590648816, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2903133112603973, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4022884865263003, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.287357328715678, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.0658830845365134, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4149283102440644, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7119624878639863, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1113474077793541, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8920318402321223, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9862443170447945, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13363649730161625, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4982633108202698, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6812947472931028, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4722558039500369, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1448995736002903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2157002854909664, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.306527600153481, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6809708793323337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5258796398481672, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10755043530828778, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1283050396542653, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6785286666341546, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1987001388682823, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4825086220040096, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5777070685226233, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.780582663305204, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41447931219658085, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7494300254327261, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2564964698026435, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.522193393739184, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13363649730161625, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4982633108202698, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6812947472931028, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2813007114618504, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1226185680521386, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8864450692866432, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8411859205174288, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6809708793323337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5258796398481672, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10755043530828778, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1283050396542653, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6785286666341546, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1987001388682823, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0865128504591872, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5777070685226233, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14102430030267255, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41447931219658085, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7494300254327261, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.726145302919843, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.522193393739184, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13363649730161625, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4982633108202698, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7989155019728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1950227617246463, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1448995736002903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2391931953960662, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.306527600153481, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.969337243050916, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5258796398481672, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4090342570051022, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1283050396542653, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4554828822954538, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1987001388682823, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4825086220040096, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4956199588682958, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.780582663305204, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.30654508923961976, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7494300254327261, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.27052974626025295, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.272173128583611, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13363649730161625, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6003945345493451, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6812947472931028, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7641572240139474, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6115098728343303, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8864450692866432, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.306527600153481, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6754067153298593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6643734213903796, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3001432432684812, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1283050396542653, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4699032099548682, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5285838733032542, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2968334336655207, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5777070685226233, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3664029666515594, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41447931219658085, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7494300254327261, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.27052974626025295, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.272173128583611, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13363649730161625, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4982633108202698, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6812947472931028, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4722558039500369, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1448995736002903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0066534723242049, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7580930574481883, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6809708793323337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.46625900010624766, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4090342570051022, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8075209296008887, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6785286666341546, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1987001388682823, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.210403646148993, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9012596213909976, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.648203913148223, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.23824268574969265, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1062777864656153, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.10712109701887707, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.522193393739184, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5640117911970379, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4982633108202698, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6812947472931028, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9156212540221591, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6560585767344183, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8864450692866432, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.306527600153481, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.392600393688481, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5258796398481672, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.202840942903297, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9794089594889879, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6785286666341546, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1987001388682823, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2968334336655207, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.49188159794587005, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.780582663305204, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41447931219658085, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7838019839683241, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2564964698026435, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.4890244634594563, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13363649730161625, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0614873563248135, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6812947472931028, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4722558039500369, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1448995736002903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2391931953960662, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.306527600153481, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3702196218123246, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5870932528995861, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.00567919754312074, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9256976448883169, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6785286666341546, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1987001388682823, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4825086220040096, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5777070685226233, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.780582663305204, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3813326544839557, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7494300254327261, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.923019069832593, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.00313154624209, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13363649730161625, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.31086339676353336, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7490540886514061, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4722558039500369, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.48750680013499714, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2391931953960662, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.6769388163376133, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6809708793323337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.44812101239228286, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4090342570051022, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1283050396542653, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7008858569390635, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.721894753441602, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4825086220040096, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5777070685226233, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.780582663305204, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3813326544839557, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6173265836340512, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.27052974626025295, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.204627851768653, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5640117911970379, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4982633108202698, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5026893771321963, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2813007114618504, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.351760059186367, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8864450692866432, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7580930574481883, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.392600393688481, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5258796398481672, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0781742319997498, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9794089594889879, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3878377594381452, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5285838733032542, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2968334336655207, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8147895759633559, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.780582663305204, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41447931219658085, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9046826013599679, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9408832712753423, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.4890244634594563, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5640117911970379, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.48347633643088916, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6812947472931028, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2813007114618504, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.49980851661051, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8864450692866432, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7580930574481883, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.392600393688481, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.773808982523408, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0781742319997498, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9794089594889879, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4699032099548682, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.792547279414263, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.067431760586222, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5777070685226233, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9867290863090206, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41447931219658085, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9592193324877922, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0093015684388265, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6933473526173828, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7925991207746137, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.27680127740689797, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6812947472931028, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4722558039500369, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1448995736002903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2391931953960662, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.306527600153481, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6809708793323337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5258796398481672, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4090342570051022, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4412526358770732, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2208276390408361, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1987001388682823, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.383371216693811, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5777070685226233, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.780582663305204, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3813326544839557, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7494300254327261, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.27052974626025295, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8754600376181751, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24942774442900004, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8716039677247616, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.367397125585545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4722558039500369, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.009280150993608682, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.696011367218976, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7580930574481883, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.392600393688481, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5258796398481672, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.05369545102937301, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9794089594889879, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4699032099548682, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1987001388682823, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4825086220040096, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.30159463362581584, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5124980296506694, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7528222133702953, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9427496989739135, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.726145302919843, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.522193393739184, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13363649730161625, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4982633108202698, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.15143072366214427, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2813007114618504, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6375742937769414, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.573557720119029, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7580930574481883, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.29536551124006255, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1248357324293865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0781742319997498, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8075209296008887, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4699032099548682, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.741261838094881, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2968334336655207, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2056685563308227, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.780582663305204, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41447931219658085, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04852962621225221, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2564964698026435, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.522193393739184, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13363649730161625, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4982633108202698, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.09408929078012607, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4722558039500369, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1448995736002903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2157002854909664, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.209480862274542, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5097691889815152, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5258796398481672, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.05369545102937301, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9256976448883169, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.012545681848617, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6536499302843239, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4825086220040096, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.49279912462206266, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.0937362417019885, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41447931219658085, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6069505727067025, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3689750332609796, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.00313154624209, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13363649730161625, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4982633108202698, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0572718847049762, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2813007114618504, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5381645583456508, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2391931953960662, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.306527600153481, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6809708793323337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5258796398481672, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8287690509866974, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7806399024916731, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6785286666341546, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.741261838094881, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2968334336655207, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5777070685226233, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9040901298442524, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3813326544839557, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1062777864656153, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.726145302919843, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.522193393739184, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13363649730161625, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6003947793851806, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6812947472931028, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2813007114618504, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1448995736002903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0399210370772427, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.306527600153481, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9760475628693916, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3005215354089428, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7668963374340444, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8075209296008887, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.012545681848617, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.741261838094881, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.354749503079404, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.49279912462206266, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.780582663305204, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41447931219658085, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1062777864656153, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3689750332609796, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4674064996025966, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13363649730161625, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6008126077944891, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7511091782604076, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4722558039500369, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1448995736002903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6087407952591153, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.4549257145501437, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5097691889815152, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5258796398481672, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.05369545102937301, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.754993128618955, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.9213664598929752, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1987001388682823, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9812896907847861, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.49279912462206266, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.780582663305204, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1426429509754763, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6069505727067025, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.27052974626025295, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.446236716592982, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7544308771322042, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17220446001722323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.987961942797984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9771181291901363, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6392437288914151, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0920522241970142, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.35599546205009536, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0113876645632442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8926283724599814, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1459439248653847, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6268437894391243, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3557704768215243, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.07716023882317127, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4106119588217454, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.027961069543121136, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0421827296701858, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.938582856144106, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.39241332792701716, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9193432594039472, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9915191735950024, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7544308771322042, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17220446001722323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.987961942797984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1351732222921251, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6392437288914151, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0920522241970142, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.35599546205009536, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9107338988584137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6705605991641006, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1459439248653847, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6268437894391243, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.00957368581771223, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.07716023882317127, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4106119588217454, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.027961069543121136, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0421827296701858, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.938582856144106, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.39241332792701716, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6898770608010762, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9915191735950024, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7544308771322042, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17220446001722323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.987961942797984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6893598589494601, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9270530524465145, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0920522241970142, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.35599546205009536, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.37069031306031675, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.29724289452428787, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9595931602881871, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.727562907361651, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.39405809155983457, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.03251103378561679, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2460736065051043, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.027961069543121136, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5778866135127705, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.8489616081014844, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6708913295801526, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.12306732258342579, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.20774965171147, enabled: true}
  - id: 10058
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
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2961030596381591, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17220446001722323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8230843071021321, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6893598589494601, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.0004013492310104283, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.48802233003131823, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6083976229303305, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.786718971468634, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8926283724599814, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3570306486803254, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6268437894391243, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5405234791170127, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.03251103378561679, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.9904695192441393, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9375954135764708, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3331900777560475, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.4952043157833463, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.26807735693510604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4934021979931248, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9915191735950024, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7544308771322042, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.042792406139754435, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.987961942797984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6893598589494601, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.0004013492310104283, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0920522241970142, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6083976229303305, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0113876645632442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8926283724599814, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5687700229330501, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6268437894391243, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.39405809155983457, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.03251103378561679, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2460736065051043, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.027961069543121136, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0421827296701858, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.212800851120746, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.49367061826839703, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7978731265405361, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.20774965171147, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7544308771322042, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17220446001722323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.987961942797984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9771181291901363, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6392437288914151, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0920522241970142, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0691008783951193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9707065332940646, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7193455435212704, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1459439248653847, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6268437894391243, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3557704768215243, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.07716023882317127, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4106119588217454, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.027961069543121136, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0421827296701858, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.938582856144106, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.39241332792701716, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9193432594039472, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9915191735950024, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1948400958999611, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17220446001722323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8887566199879584, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6893598589494601, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.0004013492310104283, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0920522241970142, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.35599546205009536, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.37069031306031675, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.29724289452428787, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.553140689999208, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.543388550052948, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.39405809155983457, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5019150477097568, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2460736065051043, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.027961069543121136, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0421827296701858, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.212800851120746, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6708913295801526, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.12306732258342579, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.20774965171147, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7544308771322042, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17220446001722323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0747660247405924, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8450918456777168, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.0004013492310104283, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0920522241970142, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0705005284305646, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3322945724344, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9706581039583893, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9624256339803234, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6268437894391243, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3950841383703906, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.03251103378561679, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9068971494678713, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.19616256403382434, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3331900777560475, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.4952043157833463, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.26807735693510604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5455423406615558, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9915191735950024, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7544308771322042, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17220446001722323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.317958172250795, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3545150002190969, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.0004013492310104283, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0920522241970142, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6541235263085552, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.786718971468634, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8926283724599814, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9569630681764083, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6268437894391243, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3568102997589346, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.03251103378561679, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9957747672788588, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.05912560760447502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4359058655663457, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.44087669661199347, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.26807735693510604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7978731265405361, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7606803459821885, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7544308771322042, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17220446001722323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.317958172250795, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3262827819681922, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6392437288914151, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0920522241970142, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8100784880557519, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9898749958831389, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8926283724599814, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1459439248653847, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6268437894391243, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3557704768215243, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.07716023882317127, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4106119588217454, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.05912560760447502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0421827296701858, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.4952043157833463, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6183003918256239, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9193432594039472, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8004935972781821, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2961030596381591, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17220446001722323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.987961942797984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8660120230353854, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.0004013492310104283, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0920522241970142, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4379802479378517, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.786718971468634, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8926283724599814, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3570306486803254, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6268437894391243, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.39405809155983457, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.03251103378561679, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5131277199839412, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0827625815003652, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0421827296701858, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.679218678699168, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3348707315269945, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5455423406615558, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9915191735950024, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5313229993204784, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17220446001722323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0747660247405924, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1489221586107926, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.0004013492310104283, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.34017485135595704, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.35599546205009536, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0113876645632442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2946544996580638, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2585492994711954, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6268437894391243, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3557704768215243, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.03251103378561679, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.083507158151765, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9375954135764708, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0421827296701858, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.0557027908534855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.26807735693510604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9201113152237523, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9915191735950024, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7544308771322042, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17220446001722323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.987961942797984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9771181291901363, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.0004013492310104283, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0920522241970142, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08190476898246496, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0113876645632442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5263212399681432, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3570306486803254, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6268437894391243, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.39405809155983457, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.07716023882317127, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4106119588217454, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.20328211738672555, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0421827296701858, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.938582856144106, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.39241332792701716, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.12306732258342579, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.20774965171147, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.24523247886754784, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17220446001722323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7056382191311488, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.23368526411819346, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.0004013492310104283, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0920522241970142, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.524174198052648, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.22773275820024774, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8926283724599814, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3570306486803254, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3851298293234142, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8233918831733689, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.03251103378561679, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5131277199839412, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.05912560760447502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0421827296701858, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.4952043157833463, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.39241332792701716, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7978731265405361, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8004935972781821, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7544308771322042, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17220446001722323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0747660247405924, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.779303149586989, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.30297501980762065, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0920522241970142, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6083976229303305, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0113876645632442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8926283724599814, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3570306486803254, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6268437894391243, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2123259353693899, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.36492769252540824, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4106119588217454, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9375954135764708, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3331900777560475, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.679218678699168, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.26807735693510604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9193432594039472, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9915191735950024, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7544308771322042, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17220446001722323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.987961942797984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3849185768067489, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.0004013492310104283, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0920522241970142, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.35599546205009536, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.37069031306031675, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7772461645148356, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3570306486803254, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.727562907361651, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.39405809155983457, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.036293846165341405, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2460736065051043, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.027961069543121136, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0421827296701858, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9869365086830915, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6708913295801526, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.12306732258342579, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.20774965171147, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.52659850563106, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17220446001722323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.317958172250795, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6893598589494601, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2655480063302721, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0920522241970142, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.35599546205009536, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0113876645632442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8926283724599814, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1459439248653847, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8216810819620028, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3950841383703906, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.03251103378561679, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2460736065051043, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.05912560760447502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8344223374187312, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.596672950229217, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4641219692967231, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9193432594039472, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8004935972781821, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7544308771322042, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17220446001722323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.987961942797984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9771181291901363, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.17563375549024668, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20361120476140687, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8571376124373721, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0113876645632442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8926283724599814, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5665383169553505, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.727562907361651, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.39405809155983457, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.07716023882317127, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4106119588217454, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.027961069543121136, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0421827296701858, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.212800851120746, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.39241332792701716, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5044756645293385, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9915191735950024, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2961030596381591, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17220446001722323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8953533197124073, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.779303149586989, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.0004013492310104283, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3659253983100574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7188416473998693, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.11772149168688, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8926283724599814, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.300062826879547, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8573276969798268, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6779873058180463, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.31068891485440575, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.818862931863708, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9375954135764708, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3331900777560475, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.679218678699168, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.439482292884372, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5455423406615558, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9915191735950024, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7544308771322042, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6809697459998085, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.368524607963236, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11013729553475182, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.0004013492310104283, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.733352871015756, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6083976229303305, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0113876645632442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.47522234619939735, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1459439248653847, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7458911721951677, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3950841383703906, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.03251103378561679, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.078794952103754, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.05912560760447502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0421827296701858, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.4952043157833463, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.39241332792701716, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7978731265405361, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8004935972781821, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2961030596381591, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17220446001722323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0747660247405924, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.27831963103497537, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.0004013492310104283, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0920522241970142, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6083976229303305, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5497136288577722, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6742528467806869, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3570306486803254, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6268437894391243, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.39405809155983457, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.11645628359133953, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5131277199839412, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9375954135764708, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3331900777560475, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.679218678699168, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.19385502362866636, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5455423406615558, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9371649358138388, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9292481811593094, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6264221188143935, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6056302288548905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.705647614379825, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7659380242645013, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7188098323805764, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2219166025064217, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7411310356573506, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.41028750193409746, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4308117920242203, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9691412801925767, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.04948701739180017, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7138408477899997, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.672236714692799, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8723906872632865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7464212412132627, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7159885942773792, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5842495575894461, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8964328001236779, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6480235999302872, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4073555987031696, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7424274128351995, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7343549088011626, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.798214651993326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7659380242645013, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.027255712586594594, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4079373943050638, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7615767393267856, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7187512123688196, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4308117920242203, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9691412801925767, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.969908715506379, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7138408477899997, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.672236714692799, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8723906872632865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4401805606999571, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7159885942773792, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5842495575894461, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8964328001236779, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6480235999302872, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.22801171697478706, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6264221188143935, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6056302288548905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.7269994418067007, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7659380242645013, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.35811387482925305, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.20147352481770983, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8018102305148216, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.41028750193409746, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4308117920242203, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4638733923856134, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.04948701739180017, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7138408477899997, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.8478686901111363, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8723906872632865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4517956779183401, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7159885942773792, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5842495575894461, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8964328001236779, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6346905445404822, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2825188556399143, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7424274128351995, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5552168264328838, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.798214651993326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.350889358307743, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3403906179501148, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2573836227800099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3049248299622365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.41028750193409746, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4308117920242203, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9691412801925767, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.06820178944922319, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7138408477899997, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.4140468132584965, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8723906872632865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2000393380913683, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3002421818953991, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5842495575894461, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8964328001236779, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6480235999302872, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4073555987031696, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7424274128351995, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.831909254263557, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6478439796401534, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9409035264748657, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2218821276259001, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9172323347877147, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3049248299622365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.41028750193409746, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4308117920242203, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9691412801925767, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.06820178944922319, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.42586271166687034, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.672236714692799, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8723906872632865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3055278174462364, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7159885942773792, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5842495575894461, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8964328001236779, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6480235999302872, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4073555987031696, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7424274128351995, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7343549088011626, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.798214651993326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7659380242645013, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0099541094803954, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2219166025064217, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3049248299622365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4056743485741716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4308117920242203, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9691412801925767, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.06820178944922319, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7138408477899997, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.672236714692799, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8723906872632865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7464212412132627, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7159885942773792, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5842495575894461, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8964328001236779, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6480235999302872, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2926720744964941, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5545432523940923, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6056302288548905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.7269994418067007, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8796904178798817, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.35811387482925305, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7413377767113509, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3049248299622365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.41028750193409746, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4308117920242203, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9691412801925767, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.17296615352492742, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7138408477899997, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.8478686901111363, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8723906872632865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4517956779183401, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7159885942773792, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5842495575894461, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.645338917815123, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6480235999302872, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4073555987031696, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7994974895282594, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7343549088011626, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.0245705693883926, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07358150704095201, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2218821276259001, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2573836227800099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3049248299622365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9659524950095929, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4308117920242203, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9691412801925767, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.30987772477818465, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7138408477899997, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.672236714692799, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6266654573653261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7464212412132627, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7159885942773792, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.25758714811015926, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8964328001236779, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6480235999302872, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8999651129319113, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7823897182357475, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6056302288548905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.61190303844513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5268477640680302, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5876987582031747, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.189944279045339, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3457739465543221, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.41028750193409746, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.559284442095688, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1419372268123267, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.04948701739180017, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7138408477899997, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6188755637943024, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8723906872632865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7464212412132627, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7159885942773792, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.25758714811015926, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8964328001236779, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7071606971914313, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3710020468501825, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5970618627838502, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9679414339550707, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8682928359030342, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2057152082678521, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1367200977994395, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08583835207406171, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1193036859183148, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6484979540934823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6223503335793326, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6268437894391243, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4918747235895484, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.10331130484969984, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.120031574664246, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.027961069543121136, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8953211462297541, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.13038874377869347, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3520275144798798, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8273231496554092, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8806470045935546, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7580280332219143, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7787825574695977, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4065971910782664, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9894642691471935, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2057152082678521, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1367200977994395, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08583835207406171, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1193036859183148, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3175807079803903, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6223503335793326, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9786106051574038, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4918747235895484, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.10331130484969984, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.120031574664246, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.027961069543121136, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8953211462297541, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.13038874377869347, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.33848221950697654, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8273231496554092, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8806470045935546, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0237959912858243, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17220446001722323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6512667818821796, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.152688632833336, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5374069881215467, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.21788877125930783, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3222490604277404, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3357640766646344, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6484979540934823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3570306486803254, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6268437894391243, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3452397222734559, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.10331130484969984, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.869016011721646, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.027961069543121136, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3265644440607953, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.24604457513352673, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3597660049344141, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7586540784144858, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2054967798901686, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8018772585025888, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.16871609115068376, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9679414339550707, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.152688632833336, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5374069881215467, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1367200977994395, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3222490604277404, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4076193193132511, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6484979540934823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3570306486803254, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6268437894391243, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4918747235895484, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.10331130484969984, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3888016497535514, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.027961069543121136, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3265644440607953, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.44657884951921845, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2705905067884362, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7586540784144858, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2054967798901686, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3710020468501825, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5970618627838502, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9679414339550707, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4873224827288536, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20502516467495333, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1367200977994395, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08583835207406171, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1193036859183148, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.849753107177383, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6223503335793326, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6268437894391243, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.788368513660263, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03081077304379308, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.120031574664246, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.25054530570502187, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.026903000547935596, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3804267704923276, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3520275144798798, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8273231496554092, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8806470045935546, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3710020468501825, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17220446001722323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4919458265727854, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.152688632833336, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5374069881215467, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1367200977994395, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3222490604277404, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7944674157637395, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2848774069880906, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.029878017814374658, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6268437894391243, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4918747235895484, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.10331130484969984, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9686612174396592, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.010471511691884032, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.40116463550433534, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.44657884951921845, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3520275144798798, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7586540784144858, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2054967798901686, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3710020468501825, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17220446001722323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9679414339550707, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.152688632833336, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2057152082678521, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1520539291658915, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08583835207406171, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1193036859183148, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3571900374785497, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.04911018199470396, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2966963099210667, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4918747235895484, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.10331130484969984, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.966739769293396, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.027961069543121136, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3265644440607953, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.44657884951921845, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3520275144798798, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8273231496554092, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2054967798901686, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3710020468501825, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5970618627838502, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.051471392654669934, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.152688632833336, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2057152082678521, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.07709931349007537, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08583835207406171, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.007487650926282, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6484979540934823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3570306486803254, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6268437894391243, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4918747235895484, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.10331130484969984, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.869016011721646, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.027961069543121136, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.21212017199088806, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.13038874377869347, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3520275144798798, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7586540784144858, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.935566084081482, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3710020468501825, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7687673359484744, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9679414339550707, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.152688632833336, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.229686783285449, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1367200977994395, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3222490604277404, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7944674157637395, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9265033834272371, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.10173794756465931, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6268437894391243, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0786956579514873, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.10331130484969984, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.869016011721646, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.027961069543121136, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3265644440607953, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2514828598486071, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.16510422546430698, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7586540784144858, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7363905689082335, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6575506513067124, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7887959351366914, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9679414339550707, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8682928359030342, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2057152082678521, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1367200977994395, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08583835207406171, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1193036859183148, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6484979540934823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6223503335793326, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6268437894391243, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4918747235895484, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.10331130484969984, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.120031574664246, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.027961069543121136, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8953211462297541, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.018515311962456038, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3520275144798798, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8273231496554092, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8806470045935546, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3710020468501825, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.440363409379539, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.306621279669185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9913588242570359, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5374069881215467, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1367200977994395, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3222490604277404, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7944674157637395, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6484979540934823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.38450703327929053, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6268437894391243, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.294964907977024, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.10331130484969984, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.869016011721646, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4521682011244038, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3265644440607953, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3088927215911322, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3520275144798798, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7586540784144858, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.3632192918466184, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3710020468501825, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17220446001722323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7020945488577628, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0615050483947457, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7109796720503563, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1367200977994395, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.038221907580624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7944674157637395, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.76452488595515, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2163380375917332, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6268437894391243, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4918747235895484, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.10331130484969984, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.1128115187463106, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.027961069543121136, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2598768881955871, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.44657884951921845, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.26451865928450713, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7586540784144858, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2054967798901686, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3710020468501825, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17220446001722323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9679414339550707, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.152688632833336, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2057152082678521, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1367200977994395, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3222490604277404, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3104329005876751, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6484979540934823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7531697959589068, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6268437894391243, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4918747235895484, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.40568128475032506, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.869016011721646, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.027961069543121136, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3265644440607953, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8211732765695131, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3520275144798798, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0157139066005645, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8806470045935546, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3710020468501825, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1450920219353094, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9679414339550707, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8682928359030342, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2057152082678521, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1367200977994395, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08583835207406171, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1193036859183148, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7346028059361023, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0636769655768625, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6268437894391243, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4918747235895484, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.10331130484969984, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.120031574664246, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.025847624788853316, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7155538443533362, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.13038874377869347, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3520275144798798, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8273231496554092, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8806470045935546, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0625210557303215, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5970618627838502, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.547413077545255, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.152688632833336, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.596187129270455, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1367200977994395, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3222490604277404, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1193036859183148, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6484979540934823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3570306486803254, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6268437894391243, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4918747235895484, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.07754792136217593, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.120031574664246, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.027961069543121136, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3265644440607953, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.44657884951921845, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3520275144798798, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8273231496554092, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2054967798901686, enabled: true}
species:
  - id: 47
    best_fitness: 10
    last_improved: 40
    created: 38
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015]
    representative:
      id: 9904
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.8999651129319113, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.571251887860883, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.4080927602577167, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.5760032849083431, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.13190281975258128, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.45212237194312005, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -3.6123846412424054, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.4713725222001726, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.24436868055074212, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.009952231551247331, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.3048444992535124, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.3734818115813764, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.7138408477899997, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.432684306864239, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.20168890351383872, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.9218014452863281, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.7531956674193996, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.45937084228352604, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 2.283875411650862, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.0693524711862223, enabled: true}
  - id: 103
    best_fitness: 10
    last_improved: 84
    created: 75
    members: [10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084]
    representative:
      id: 9979
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.8999651129319113, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.6264221188143935, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.6056302288548905, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.798214651993326, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.7659380242645013, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.35811387482925305, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.2573836227800099, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.3049248299622365, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.41028750193409746, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.4308117920242203, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.8063823874279824, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.04948701739180017, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.5113538747904394, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 3.672236714692799, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.25518120817161205, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.7464212412132627, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.7159885942773792, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.838509144866705, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.8964328001236779, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.6480235999302872, enabled: true}
  - id: 111
    best_fitness: 10
    last_improved: 94
    created: 81
    members: [10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037]
    representative:
      id: 9918
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.6295070369576676, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.06212992276046911, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.798823189934291, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.1153467402828596, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.0351138710022239, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.8385751967700574, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.42822576125325607, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.0749721824628775, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.5322468019511379, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.013044800019856848, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.3137308404368706, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.5785834490145555, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.4022884865263003, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.8564789339610481, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.0658830845365134, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 2.4149283102440644, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.183406892049582, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.8711103871956787, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 2.7612020154657086, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.7527102115216773, enabled: true}
  - id: 115
    best_fitness: 10
    last_improved: 90
    created: 84
    members: [10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10048, 10051, 10052, 10054]
    representative:
      id: 9946
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.36298091466525634, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.6266839096928725, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.7077632323091014, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 3.0797788286085552, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.1448995736002903, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.2157002854909664, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -3.306527600153481, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.6809708793323337, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.6649943276871799, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.36533260078286817, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.629607840879969, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.6785286666341546, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.1987001388682823, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.4825086220040096, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.5384555733879217, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.780582663305204, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.41447931219658085, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.7494300254327261, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.2564964698026435, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.522193393739184, enabled: true}
  - id: 120
    best_fitness: 10
    last_improved: 87
    created: 85
    members: [10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10089]
    representative:
      id: 9960
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.7544308771322042, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.17220446001722323, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.979725133048576, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.6940021460993924, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.6392437288914151, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.0920522241970142, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.35599546205009536, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.2728884849190878, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.8926283724599814, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.1459439248653847, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.6268437894391243, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.3557704768215243, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.07716023882317127, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.4106119588217454, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.027961069543121136, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.0421827296701858, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.938582856144106, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.39241332792701716, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.9193432594039472, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.9937738419374118, enabled: true}
  - id: 139
    best_fitness: 8.640151964131457
    last_improved: 99
    created: 98
    members: [10085, 10086, 10087, 10088, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9996
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.13033148573560882, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.17220446001722323, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.9679414339550707, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.152688632833336, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.3874494489996263, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.1367200977994395, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.39250455628685943, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.453212240527153, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.6484979540934823, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.3570306486803254, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.6268437894391243, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.660826477592046, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.10331130484969984, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.869016011721646, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.027961069543121136, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.3265644440607953, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.9094939423333644, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.3520275144798798, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.7586540784144858, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.1270046442449912, enabled: true}
  - id: 140
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10046, 10047, 10049, 10050]
    representative:
      id: 10046
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.5640117911970379, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.4982633108202698, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.5026893771321963, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.2813007114618504, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.351760059186367, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.8864450692866432, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.7580930574481883, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.392600393688481, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.5258796398481672, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.0781742319997498, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.9794089594889879, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.3878377594381452, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.5285838733032542, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.2968334336655207, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.8147895759633559, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.780582663305204, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.41447931219658085, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.9046826013599679, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.9408832712753423, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.4890244634594563, enabled: true}
  - id: 141
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10053]
    representative:
      id: 10053
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.13363649730161625, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.6003947793851806, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.6812947472931028, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.2813007114618504, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.1448995736002903, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.0399210370772427, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -3.306527600153481, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.9760475628693916, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.3005215354089428, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.7668963374340444, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.8075209296008887, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.012545681848617, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.741261838094881, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.354749503079404, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.49279912462206266, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.780582663305204, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.41447931219658085, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.1062777864656153, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.3689750332609796, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.4674064996025966, enabled: true}
  - id: 142
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10063]
    representative:
      id: 10063
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.7544308771322042, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.17220446001722323, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 3.317958172250795, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.3545150002190969, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.0004013492310104283, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.0920522241970142, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.6541235263085552, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.786718971468634, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.8926283724599814, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.9569630681764083, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.6268437894391243, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.3568102997589346, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.03251103378561679, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.9957747672788588, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.05912560760447502, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.4359058655663457, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.44087669661199347, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.26807735693510604, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.7978731265405361, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.7606803459821885, enabled: true}
champion:
  fitness: 10
  generation: 3
  genome:
    id: 336
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.347978305315745, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.13195319924081717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.21938488108245102, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3763904640295883, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20125873461768995, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3199035979209477, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.28456215578265304, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7434416655069231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.05684398159840784, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.47900652113163933, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9417818394143587, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7368596004662358, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.03866755432028879, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.09350891239778569, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.16106295528371883, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5762760460943347, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9008656203613381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9561483754617932, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.10598363137593725, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7627309569953862, enabled: true}
history:
  - [0, 0.002245318478552967, 2.2453254698992332e-05, 0.00022340636082074939, 0, 5, 4, 6, 20, 0]
  - [1, 0.005802696575057251, 9.574337218024811e-05, 0.0006208187592314403, 0, 149, 6, 6, 20, 0]
  - [2, 8.002244892333254, 0.22161486667609537, 1.1951806031932601, 0, 222, 7, 6, 20, 0]
  - [3, 10, 0.7434673482886339, 2.074485571318282, 0, 336, 7, 6, 20, 0]
  - [4, 10, 0.5426336396808303, 1.574266429263284, 0, 400, 6, 6, 20, 0]
  - [5, 10, 0.8450762196523788, 1.9403409979463324, 0, 500, 2, 6, 20, 0]
  - [6, 10, 0.8330655106087762, 2.060634586489675, 0, 637, 3, 6, 20, 0]
  - [7, 10, 1.042970222786042, 2.162370835546158, 0, 721, 3, 6, 20.01, 0.01]
  - [8, 10, 1.244648072950757, 2.2512395238691094, 0, 800, 3, 6, 20.03, 0.03]
  - [9, 10, 0.6374039084271665, 1.7394164413543285, 0, 900, 5, 6, 20.01, 0.01]
  - [10, 10, 1.0229245164827807, 2.1384771152798137, 0, 1000, 4, 6, 20.01, 0.01]
  - [11, 10, 1.066366806204642, 2.232313603463244, 0, 1155, 7, 6, 20.01, 0.01]
  - [12, 10, 1.5570953963396716, 2.658334649194734, 0, 1200, 5, 6, 20, 0]
  - [13, 10, 1.0063211328833228, 2.3508763684902707, 0, 1303, 5, 6, 20, 0]
  - [14, 10, 1.1415211869475492, 2.4017797790057447, 0, 1425, 5, 6, 20, 0]
  - [15, 10, 1.1961124927257363, 2.285638725512583, 0, 1524, 6, 6, 20, 0]
  - [16, 10, 0.9025892177890527, 2.2682649437062, 0, 1613, 7, 6, 20, 0]
  - [17, 10, 1.3745710877269297, 2.705087513225541, 0, 1720, 7, 6, 20, 0]
  - [18, 10, 1.3364775964356495, 2.496401680685859, 0, 1817, 9, 6, 20.01, 0.01]
  - [19, 10, 1.5421590763672273, 3.0115264729524527, 0, 1900, 6, 6, 20, 0]
  - [20, 10, 1.4905999889045896, 2.626151495678655, 0, 2000, 7, 6, 20, 0]
  - [21, 10, 1.276157771213526, 2.602102061043685, 0, 2100, 6, 6, 20, 0]
  - [22, 10, 0.9812895781215214, 2.230926299505064, 0, 2200, 9, 6, 20, 0]
  - [23, 10, 1.509001019126779, 2.6575518899588957, 0, 2300, 7, 6, 20, 0]
  - [24, 10, 1.5579978916330188, 2.6938361988281363, 0, 2400, 8, 6, 20.01, 0.01]
  - [25, 10, 1.5872496358842907, 2.6667171818285738, 0, 2500, 8, 6, 19.96, 0.03]
  - [26, 10, 1.4854701388621623, 2.4604894147073004, 0, 2600, 8, 6, 19.82, 0]
  - [27, 10, 2.034312835174812, 3.0480209521003494, 0, 2700, 7, 6, 19.9, 0]
  - [28, 10, 1.5699926860977496, 2.64670468914391, 0, 2800, 6, 6, 20, 0]
  - [29, 10, 1.3441783072770912, 2.362410793352791, 0, 2900, 7, 6, 20, 0]
  - [30, 10, 1.5515047664182218, 2.8940034911295425, 0, 3000, 6, 6, 20, 0]
  - [31, 10, 1.7267916864942208, 3.1131988417601577, 0, 3100, 6, 6, 20, 0]
  - [32, 10, 1.5599827860545803, 2.9866967547401737, 0, 3200, 7, 6, 20, 0]
  - [33, 10, 1.6667764800255853, 3.0287449429130087, 0, 3300, 8, 6, 20, 0]
  - [34, 10, 1.5287376842443703, 2.8818947013661624, 0, 3400, 9, 6, 20, 0]
  - [35, 10, 1.6593989067346007, 2.7861009919682065, 0, 3500, 9, 6, 20, 0]
  - [36, 10, 1.7484801640482441, 2.880737203366211, 0, 3600, 6, 6, 20, 0]
  - [37, 10, 2.2644012491208043, 3.3104084485986984, 0, 3700, 6, 6, 20, 0]
  - [38, 10, 1.9286040280958512, 3.005027643474611, 0, 3800, 9, 6, 20.02, 0.02]
  - [39, 10, 1.9935835785292269, 2.96246062457362, 0, 3900, 8, 6, 19.94, 0.03]
  - [40, 10, 1.409050279677999, 2.461370055340017, 0, 4000, 10, 6, 19.97, 0.01]
  - [41, 10, 1.2903460232285409, 2.4032453321484324, 0, 4100, 8, 6, 20.01, 0.01]
  - [42, 10, 1.6071835782986046, 2.715612133358855, 0, 4200, 12, 6, 20, 0]
  - [43, 10, 1.831309536617529, 3.1475187630470525, 0, 4300, 13, 6, 20, 0]
  - [44, 10, 2.192486559635197, 3.22734225016697, 0, 4400, 8, 6, 20, 0]
  - [45, 10, 1.8744889662216235, 3.100072330322, 0, 4500, 7, 6, 20, 0]
  - [46, 10, 1.9258881856822894, 3.0278849070134464, 0, 4600, 8, 6, 20, 0]
  - [47, 10, 1.519002206962279, 2.7616978265330405, 0, 4718, 5, 6, 20, 0]
  - [48, 10, 1.626544271044659, 2.840746602734629, 0, 4820, 6, 6, 20, 0]
  - [49, 10, 1.5659840209268092, 2.8785909016496336, 0, 4926, 8, 6, 20.01, 0.01]
  - [50, 10, 1.6716852906559334, 2.787649053983742, 0, 5012, 10, 6, 20, 0.04]
  - [51, 10, 1.9980518436926247, 3.110730555468653, 0, 5114, 8, 6, 20.01, 0.01]
  - [52, 10, 1.8958591016953315, 2.867019481255218, 0, 5219, 8, 6, 20, 0]
  - [53, 10, 1.560443464238189, 2.794300131753948, 0, 5310, 9, 6, 20, 0]
  - [54, 10, 1.535736453871784, 2.7411598791440257, 0, 5400, 6, 6, 20, 0]
  - [55, 10, 1.4714505871004255, 2.519172749130187, 0, 5500, 6, 6, 20, 0]
  - [56, 10, 2.082393870029003, 3.388062574333678, 0, 5600, 6, 6, 20, 0]
  - [57, 10, 1.7101593082228137, 3.081218990004111, 0, 5700, 4, 6, 20, 0]
  - [58, 10, 1.9318019806822064, 2.983511251531442, 0, 5800, 5, 6, 20, 0]
  - [59, 10, 1.8118824414890957, 3.0161680435884652, 0, 5900, 6, 6, 20, 0]
  - [60, 10, 2.11301945684101, 2.930750282349415, 0, 6000, 6, 6, 20, 0]
  - [61, 10, 1.7188263396047676, 2.7789181573244326, 0, 6100, 5, 6, 20, 0]
  - [62, 10, 1.8157763425438103, 2.7473269901672257, 0, 6200, 5, 6, 20, 0]
  - [63, 10, 1.5078414960054998, 2.5813875684071257, 0, 6300, 7, 6, 20, 0]
  - [64, 10, 2.0951400942099143, 3.147843902206435, 0, 6400, 9, 6, 20, 0]
  - [65, 10, 1.4424198665090093, 2.8235265590563143, 0, 6500, 8, 6, 20, 0]
  - [66, 10, 1.677319562639846, 2.465481183988806, 0, 6600, 9, 6, 20, 0]
  - [67, 10, 1.813058503686045, 2.5714555636890024, 0, 6700, 8, 6, 20, 0]
  - [68, 10, 1.6258664342628537, 2.640207660827719, 0, 6800, 7, 6, 20, 0]
  - [69, 10, 1.560082765429564, 2.5978386740819714, 0, 6900, 6, 6, 20, 0]
  - [70, 10, 1.8125726704468814, 2.756946987580447, 0, 7000, 7, 6, 20, 0]
  - [71, 10, 1.450995974514029, 2.707922860338039, 0, 7100, 5, 6, 20, 0]
  - [72, 10, 2.3648022715887995, 3.4500716693270377, 0, 7200, 6, 6, 20, 0]
  - [73, 10, 2.23402231953425, 3.3237504230157593, 0, 7300, 8, 6, 20, 0]
  - [74, 10, 1.9562653794705853, 3.0087055168989543, 0, 7400, 6, 6, 20, 0]
  - [75, 10, 2.409855994693899, 3.3018991600482797, 0, 7500, 7, 6, 20, 0]
  - [76, 10, 2.251485270322872, 3.1756437162104088, 0, 7600, 8, 6, 20, 0]
  - [77, 10, 1.6062652189972568, 2.7642721875772756, 0, 7700, 9, 6, 20, 0]
  - [78, 10, 1.9377791304444512, 3.021296164656462, 0, 7800, 8, 6, 20, 0]
  - [79, 10, 2.1212502371813, 3.122041530725509, 0, 7900, 7, 6, 20, 0]
  - [80, 10, 1.2769436446976508, 2.3348646232012586, 0, 8000, 9, 6, 20, 0]
  - [81, 10, 2.0500698651453986, 2.8502540014276767, 0, 8100, 8, 6, 20, 0]
  - [82, 10, 2.3988663040223583, 3.179565755024032, 0, 8200, 9, 6, 20, 0]
  - [83, 10, 2.3044338862416707, 2.972600798623513, 0, 8300, 8, 6, 20.01, 0.01]
  - [84, 10, 2.6125350424080613, 3.4079335545775042, 0, 8400, 8, 6, 20, 0]
  - [85, 10, 2.464628372007048, 3.279910794424965, 0, 8500, 11, 6, 20, 0]
  - [86, 10, 1.9837362262149332, 3.1277041169813695, 0, 8600, 10, 6, 20, 0]
  - [87, 10, 2.2307548030325752, 3.2553409647319427, 0, 8700, 8, 6, 20, 0]
  - [88, 10, 2.502177429214538, 3.2502096197137345, 0, 8800, 10, 6, 20.01, 0.01]
  - [89, 10, 2.4976129944094256, 3.2928256089488435, 0, 8904, 8, 6, 20.01, 0.01]
  - [90, 10, 1.9918874955944392, 3.0651419998946547, 0, 9000, 8, 6, 20, 0]
  - [91, 10, 2.1879909095040646, 2.924337510964331, 0, 9100, 9, 6, 20, 0]
  - [92, 10, 2.1031282007656493, 3.1027273596332816, 0, 9200, 8, 6, 20, 0]
  - [93, 10, 2.4892201590026786, 3.467933552713503, 0, 9300, 9, 6, 20, 0]
  - [94, 10, 2.2261879850642328, 3.2424823517811503, 0, 9400, 6, 6, 20, 0]
  - [95, 10, 2.0085922430897787, 3.297045940849454, 0, 9500, 6, 6, 20, 0]
  - [96, 10, 2.6255831825368388, 3.886216873682172, 0, 9600, 6, 6, 20, 0]
  - [97, 10, 2.0403959623447148, 3.176850167719078, 0, 9700, 7, 6, 20, 0]
  - [98, 10, 2.1551896145982044, 3.1749738150124753, 0, 9800, 8, 6, 20, 0]
  - [99, 10, 2.459398284766921, 3.1029547950571983, 0, 9900, 7, 6, 20, 0]
# checksum fnv1a64 04260431f711e196
