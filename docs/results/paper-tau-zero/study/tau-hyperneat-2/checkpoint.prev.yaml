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

rng: 6381626719303467521 17059858989623922512 15735816221034114217 10468997135708057441 276972292957979522 10627920383395982064 12760998561810808082 7384965210076149842 6814543621637517402 13919868447765265151 16732676655277277690 12770989629608651525 13344234757997440302 15288996215623318363 13984356843204477952 5888756424270522228 12386101858779755664 9272409310728605585 6142775700937712681 15649467208322975319 1595885385185897032 13019288656173823056 16046912018103146677 7401728558283845549 17546381193456087569 5859695416043011175 6741825564796247623 12789033767265285772 10752845391724415485 12026559223700196811 424086907720314091 11942176771702748678 18099842006168096080 2426079053949172064 9758859984805850548 1526898553189859081 1638048684765853787 708335651920051325 15157353023608993430 13862858991318317980 3585185536224197130 13823566580695722676 714651111901561694 14897647072069201669 3703692722522161895 11869405905681102693 8127193016943279009 7024314540677555257 4579430164051950523 10580789435597691711 7280953746303011814 16369465053892814600 11427804820915223296 17280989592501825597 12271625164298615135 3493743460376397054 12716487283018478401 1108611801706792464 8943575868775902927 16908183518360430541 9463055971444762587 11061397025533681575 16368146787376700420 13425821935927943882 12198622370285413623 12513309603033642014 18008117708458492804 8111157355610503301 6654448693437025526 579181894296007284 15735630530927103142 59804589400229816 11491452706346824930 14264558818356430620 2765795111502401241 16043070957147477390 15720894991022745507 12527082481748473372 16525830418363922585 4795621409795596911 11263763076390064400 6305810033531777589 1127575371594648465 6206802880650086403 7554400528390730550 16203853118232716284 3567409417729720683 17924986609253359774 15915061248868268354 941220087557089839 7222339867795099220 2030524339923310541 12724021799226035830 12190798287636342276 3029563516318309611 15061410468700448405 17228276991297683800 10653819694521330436 11600512639733889421 7012393022192472542 17664448421531915016 2776655854498838275 8388361161525022390 2000501878300578506 1618966043904084572 11872660594516966363 9810945874414880519 16264360371714003362 13461829028214024512 16149563565863403693 369015140646368578 10203282300542950131 5133563759167129743 14332775138396042188 14282841228899889518 1061296607648719550 3966133549355966779 3050744202840680789 14148952576481245440 16623684907299107794 16880303555683263109 13252434902655408272 12009711562441489938 2427214180258534892 1319271693694371017 9648948549627806585 11644064687030131765 13330041290764034909 2115866536470208793 6904973527978199103 8985707733454252599 8489387941717114486 3815363345524046189 17533076796212313607 18098718232177477520 14989541749868007727 625067997192278676 11874315504393627389 8969301092899805600 11012219891451186890 9853223205844662342 13591518242524104335 10386098262212611501 12718384964599143103 528550388755715056 13090886971753552349 14609718221002553428 2907210965128062517 13833952860142927897 12720289492894130813 6521945248492905098 11990205207147121327 21152472136583898 1669046504626386844 6581468448108887682 13286245618027278578 3355051913662734533 4214344953484977927 16862918281515220219 10626342832130956556 497169641220951721 7849379751515664299 948626731840799017 9185364073230003928 3576372063392368393 15500144566212139277 16510910237679608312 9305015072147350032 12111666851288041404 6444102569673092320 505306968153942481 15929077606330905198 4225885766715550874 9896772738858825658 13881732047003324436 6599275731059717232 13171490033392741633 3446766742753106368 2373447896038447253 1830688982068033021 11453825232951843605 9173414612445429507 5790776466125031017 13134233343758280442 3350136170242595831 6186892726863633447 10382055526028442352 3552842036027195271 4829019015808005302 4392019999641642420 5395072427352414892 14172257232373229354 7538724986612219711 4547133869441146983 10521478796413280392 1562873237929361570 17071205530338522719 5447001065696409522 10525335726281987857 1321885359039103798 4325077856940202471 5332233095832345816 18435185581953489299 7571111508056434951 7777605237185624126 10375864711324698279 6260884302980502833 954153899339081583 13412167118650961125 1721573047657173447 11276320388408702848 8684773620776594598 3560125563865902900 17839882545321742078 4151547186864059010 5312604927528894987 8629921505665150945 13832842942500498592 7915860001367781275 2797822246855878313 7002797536338761660 17816610462722967087 11181723762399277703 14881126228268094618 12469221608700185187 7733287611417078220 370017586848478294 13443503631075396706 1125165290808691641 10396200194844400949 2698978272855258394 14098489952800300318 7213724790891679875 10224384396103625153 792055613166052333 7686642558592089369 10725397514884537083 923904068432986329 5366448468485895997 7239088088124895362 15249541426291279551 5654111627321465838 5375294877103963021 5180990509124926209 3454621139380610612 14109839556747412834 276939497215371839 7989307483645228477 4563957421086690038 11303915923030706182 7332212754034667660 12232992942981758270 4978690600232648185 1166135989181989444 3313273760889210473 11577771027637484993 15963350212442784273 9963701464681863353 9641137266631043818 6701338180642706119 1778191712876681725 5938595552756040562 5663456094785651718 10123418152556417992 9661762424934769062 6395769530081309915 4254192278592787197 8960940123047107947 13047454033837737264 13476053258713534562 18196472360345171753 9449520389897330894 10361562408128696977 10834914599247465405 9761006347149126703 4825833419747609484 8176468536633250237 6283399850170885374 17228676789758431077 4780213943620889358 14134573583867451849 12859837665138340770 3072708034377439481 8081576081404923322 9584164215249778781 14705385612898387281 258348682914839345 350839720317129181 3283256208977773808 6681952090375101616 4737851068345217861 3015607529421338273 1926116244269742564 5982935358923139432 1529908195550884847 9916741222051127255 1686638095545767434 5656342629144147752 2673029725858328294 13936339627581684881 12882377011879800562 15208969107826521364 3799207221700134289 2100672141132382740 880397160509120739 14153580335889650144 13926177589601616344 3933499630669125637 17658500907672862120 16859113641707846284 6853358384841747652 6703102305876699163 52
next_genome_id: 10000
next_species_id: 143
threshold: 6
innovations:
  next_node: 13
  next_innovation: 28
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 10, 22], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 9, 20], [2, 12, 26], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 11, 24], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [9, 6, 21], [10, 8, 23], [11, 6, 25], [12, 7, 27]]
  splits: [[0, 8, 10], [2, 6, 9], [2, 7, 12], [3, 6, 11]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6666351520148945, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4140905011893832, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8771771726199744, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2911587683012993, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0841306268922217, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07135994348314995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.29086178142820107, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44247082439485486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3714692662284266, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08220416591684554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5348444617991381, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6652555516383676, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.880735063769837, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2277537044150919, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.23404342400842104, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.056837585554913916, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.0919724041549595, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4154660064778316, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.18435591325977047, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6435407974818539, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4648751501831936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4140905011893832, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1334901854691641, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1194843650615931, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0841306268922217, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.33502587967633984, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9435565876259802, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44247082439485486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7100206399030451, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08220416591684554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5348444617991381, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.12179544758544072, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.880735063769837, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2277537044150919, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.23404342400842104, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.10025287201334887, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9420415338899482, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5543998946527524, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.18435591325977047, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07236270745866336, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5548321172574375, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7175425754720348, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1743226880591386, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1671113111048773, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0841306268922217, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8576553899377349, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5602340477717873, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.20364442290712448, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7524651252172683, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9478399267563087, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.000500000257879, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.34866558069310005, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.6561282366876315, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1074982276767944, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.23404342400842104, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.010805993877182, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2893833823401204, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0812982776040456, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.458275307305622, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6543506964638358, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6666351520148945, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3500958136432564, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1743226880591386, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.45703193819325716, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0841306268922217, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.263294136306476, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5602340477717873, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44247082439485486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0108331368242998, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.46308795667093317, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6644018969812961, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9531812811550412, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.880735063769837, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1598811083321015, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.23404342400842104, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.10025287201334887, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9420415338899482, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0812982776040456, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.13388197554497255, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6543506964638358, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6666351520148945, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.008228275834097298, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8771771726199744, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.45703193819325716, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0841306268922217, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07135994348314995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.29086178142820107, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44247082439485486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7100206399030451, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08220416591684554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5348444617991381, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7635428628743932, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.18100887273439348, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1598811083321015, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3504314506595859, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.056837585554913916, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.0919724041549595, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8357661822553472, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.18435591325977047, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6435407974818539, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6666351520148945, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4140905011893832, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.709465103116279, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4213424743827395, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7509281840463675, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0008691149715758795, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.29086178142820107, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.20364442290712448, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.06217041669906653, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.28323383602266633, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5348444617991381, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6652555516383676, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.880735063769837, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.047831148729464805, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.10961976257332762, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9644868632293367, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9420415338899482, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7144588624071194, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.810281857087999, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6435407974818539, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8571610840363703, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4140905011893832, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9611143442232292, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.45703193819325716, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0841306268922217, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.263294136306476, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3909022493941279, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44247082439485486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0108331368242998, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08220416591684554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.46012382386150186, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.34866558069310005, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.880735063769837, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1598811083321015, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0683471994507974, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.10025287201334887, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9420415338899482, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8357661822553472, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.07501301459378154, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2946124061501634, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8516344633455026, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4140905011893832, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6973881061192853, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7527189193051866, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0841306268922217, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07135994348314995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7472799684453693, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44247082439485486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3714692662284266, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8541340462264826, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5221183154405282, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5967233031259691, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.880735063769837, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1074982276767944, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.28867249884666496, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.056837585554913916, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.0919724041549595, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5885018347554002, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.18435591325977047, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3510833341674466, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6666351520148945, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3313182506986476, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1414741519562155, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5634595289421201, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0841306268922217, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.134081404659478, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2976212485376915, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44247082439485486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3714692662284266, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08220416591684554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5348444617991381, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8454508475557926, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.880735063769837, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1925324973851117, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.23404342400842104, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.056837585554913916, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9420415338899482, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8357661822553472, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.18435591325977047, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.27135185290426517, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6666351520148945, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4140905011893832, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7309073459126667, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2911587683012993, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4001084396863973, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07135994348314995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.29086178142820107, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44247082439485486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7100206399030451, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.47154961322893485, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5348444617991381, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.44852101583921, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0889557034622415, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2277537044150919, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.010304192034545412, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.056837585554913916, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.0919724041549595, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4154660064778316, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.15732612676985708, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6435407974818539, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6666351520148945, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1529242905001502, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1414741519562155, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.156227760717743, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.112157186660738, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07135994348314995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5602340477717873, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44247082439485486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0108331368242998, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08220416591684554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5348444617991381, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6561475571771922, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.880735063769837, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1598811083321015, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.23404342400842104, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.10025287201334887, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9420415338899482, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8357661822553472, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7760253084232391, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5830192063169545, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.12809101898819075, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.28020436740634025, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0652617256826917, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5322000525166528, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.145644251957608, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5454730437784255, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11393685193174824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.895143148113609, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.6244483814521042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2469691285889066, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.015109347097553155, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6115401434010318, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3390506382598253, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7753696049072405, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.336748177718171, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.49837521712485733, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8752873213659791, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2024967591600999, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6480434942177057, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.04946070966678946, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.27790787877383233, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.41709646360244396, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.246022584902128, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6860780998346159, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.18792442269047493, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0810417225626548, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4091413646127706, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.129411306268709, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.029712989851906, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.086968671879737, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.015109347097553155, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3946099549782254, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.34095846120224993, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6209781629029296, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7649331928223266, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4773979448115337, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2624049024325126, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.7100199015080984, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.241259629356517, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5169737828235349, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.27790787877383233, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6866938925264403, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.65280527960489, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5322000525166528, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8699682466876966, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5454730437784255, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3858547713071041, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3196991123651476, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.029712989851906, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.086968671879737, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.28509541482233924, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6115401434010318, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.42434072424238023, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6209781629029296, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7832352548550655, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4773979448115337, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8752873213659791, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.7100199015080984, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.241259629356517, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3543986486860029, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.27790787877383233, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.41709646360244396, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.246022584902128, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.37533013848965996, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.13682120450409085, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5454730437784255, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5390304215658981, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.895143148113609, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.029712989851906, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2469691285889066, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.015109347097553155, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6115401434010318, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.37592654049879703, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7753696049072405, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.336748177718171, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.49837521712485733, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8379904312436712, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2024967591600999, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.241259629356517, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.005576505796589637, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.27790787877383233, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.28020436740634025, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4797854165537956, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6360185204710506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8699682466876966, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5454730437784255, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11393685193174824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.008565338395805033, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1783825939961172, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5451774100484823, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4982196847010364, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.956946067997037, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3390506382598253, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6209781629029296, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7832352548550655, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.49837521712485733, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8752873213659791, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1701291725290264, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6480434942177057, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.04946070966678946, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.27790787877383233, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.41709646360244396, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.246022584902128, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5322000525166528, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8699682466876966, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9790129892825166, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3858547713071041, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0610448559914814, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.029712989851906, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2149910723121213, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.015109347097553155, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3243199598222531, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.0802490348457145, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6209781629029296, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7832352548550655, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2731273996271597, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8752873213659791, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.144053902874001, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.21775469201677877, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9013054570655091, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3837455037118092, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9141739026095466, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6286546493376868, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7231484188573237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3246853697518757, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6211709415547593, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9866341830112126, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.0839994936818593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1313083667973096, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3265023499883886, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9482123336215451, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.12449113570193032, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5947085167922218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.725849415304799, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.9675472553537383, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7637970606138302, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0656569096156125, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3781326966432683, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6086769286836438, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2916400521762208, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3837455037118092, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5546641936215645, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5263405722194958, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7231484188573237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9335922532282663, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6211709415547593, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9866341830112126, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.073730034391839, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1313083667973096, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.2388785739863977, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4654059772821206, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2440046194634372, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.21815771777434428, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.725849415304799, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.36164346191815, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.466397662654954, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0656569096156125, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6713401499841294, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6086769286836438, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2916400521762208, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.229202350388744, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9141739026095466, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6286546493376868, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.547888876571963, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.44416233683222517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2479009328335504, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7629470086132362, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2766128552003251, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17930889222469915, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4298482996861968, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9482123336215451, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6295809843846427, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5947085167922218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.399035576989379, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.803923283434592, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.12847457355452607, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.833403932418348, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.886084828760842, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4030990416462534, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5576852972150053, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3837455037118092, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6359387505381255, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.353001415862057, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2284949921881736, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2616084249584945, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8253222046985922, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.142673007151574, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.37907718954864, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2038853031302994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.1369071427143673, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.101270506650872, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.21467666890594717, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.26166891205282516, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1820916504484222, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.9675472553537383, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.04365574084192994, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2268013680163374, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3781326966432683, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6086769286836438, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7225497130937493, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0578274992746506, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7344806952582754, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6286546493376868, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7231484188573237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.44416233683222517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8253222046985922, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9411856646968059, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.303749696372616, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2038853031302994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5314179061582665, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8868484717797277, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.21467666890594717, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9085314955334031, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0344927940086288, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.9675472553537383, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.04365574084192994, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.833403932418348, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3781326966432683, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5686526275635089, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5576852972150053, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0578274992746506, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9141739026095466, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6286546493376868, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.42120621998733276, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.44416233683222517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.645587619266186, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36961822045766973, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.20041781338725978, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0576719143336086, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.818180165444726, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5464866228728282, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.12449113570193032, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5947085167922218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.725849415304799, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.7019220284429384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.12847457355452607, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.49663549628118164, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.886084828760842, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6086769286836438, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5576852972150053, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3837455037118092, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1829619573099217, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.605338134203825, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.36586409871661263, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3246853697518757, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6211709415547593, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9866341830112126, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.0839994936818593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1313083667973096, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3265023499883886, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9652400706658454, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.12449113570193032, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4077971600486988, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.725849415304799, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.9675472553537383, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8002009919123652, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0656569096156125, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3781326966432683, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.35690726620169244, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2916400521762208, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.652045374200844, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9141739026095466, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6286546493376868, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.23561711769877225, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2616084249584945, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8253222046985922, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7348881484003873, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.37907718954864, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1313083667973096, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5051806117552391, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9482123336215451, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.12449113570193032, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5947085167922218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.725849415304799, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.8301878876217765, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.463422919689712, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0656569096156125, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3781326966432683, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6086769286836438, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2916400521762208, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.40731553640413365, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8819594286025305, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7887616469105722, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.084517623528399, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3350084119488018, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.19851919392028955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.94815022813484, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8650160807262711, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8362708461132264, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6623755967980625, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9450568494768858, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.920894213219625, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7995629255772039, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.017080568406474, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9745864887881714, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2321519369294463, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.204222991787461, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2487866774316313, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3094794073905271, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1168101219085386, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2496971188948236, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34466246731604944, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7887616469105722, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.084517623528399, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7678621243707889, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.40765204263967436, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7655398278285821, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8568499507995254, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7365349269453789, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4463716363510883, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0703622567407298, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8514976785434172, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7995629255772039, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.02444698276924906, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9745864887881714, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.39922383842430814, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.204222991787461, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2487866774316313, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3094794073905271, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7162234955097393, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2496971188948236, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8819594286025305, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7887616469105722, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.016742175407047, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3350084119488018, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.40765204263967436, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.34225575569281297, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8568499507995254, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7365349269453789, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4463716363510883, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8445198743716122, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.117718991234168, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.06663604353304953, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.02444698276924906, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9745864887881714, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.18020636727455525, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.204222991787461, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2487866774316313, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3094794073905271, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7162234955097393, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.40731553640413365, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8819594286025305, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7887616469105722, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3372989161192876, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3350084119488018, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.19851919392028955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.94815022813484, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9080551182105774, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8362708461132264, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.425942304656001, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.21567123831007995, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.920894213219625, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7995629255772039, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.017080568406474, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9745864887881714, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.04012537486634288, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.05542726354388905, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2487866774316313, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3094794073905271, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1168101219085386, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6558499957519921, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2693282560710903, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7887616469105722, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4183561156198692, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3350084119488018, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.19851919392028955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3589861753627523, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6169233845990619, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8362708461132264, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6623755967980625, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9450568494768858, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.920894213219625, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6387230954834868, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.017080568406474, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.59142736293863, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2321519369294463, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.204222991787461, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2487866774316313, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3094794073905271, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1168101219085386, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.18726098044767053, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.32521859800586, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9211896613644528, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.895756646864818, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5922235696631818, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1859676864306734, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6045100559242578, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5153133876184599, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1864261492105694, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5508668624664589, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.14523035711570798, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7851539139695651, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.34009415710515534, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.576501537860251, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8673111887586464, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.37176475853774227, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.0160232439785366, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0698658969750101, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.07485281068498073, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.12157564494882445, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.11553627315191917, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.875020100132327, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7894802194185326, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8286294443999063, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8093047245466802, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2378128151834666, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9183627538940812, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7228779166502497, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1864261492105694, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8419470575274531, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4267319049547956, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7851539139695651, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8320573054466522, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7867227853305222, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.584358960427728, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.37176475853774227, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8425779240199658, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.37663937069136977, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.579631355171184, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6078880593199436, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18889276162834945, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.32521859800586, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7894802194185326, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8286294443999063, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8315964312305503, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.649395690627113, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9183627538940812, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7039447967391911, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7249654944870643, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3432155492181136, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.684343459853151, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7851539139695651, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6546121093931724, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7867227853305222, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8673111887586464, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.22695117374019658, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4821525631870867, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7103058479186806, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.18732560443064888, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6078880593199436, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.18726098044767053, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.32521859800586, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.582266052286868, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.895756646864818, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5922235696631818, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1859676864306734, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6045100559242578, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5153133876184599, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.172516037504257, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5508668624664589, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.14523035711570798, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7851539139695651, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.34009415710515534, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7348681505608392, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7564118360914598, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3924028194952127, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.0160232439785366, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0792964504658276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.07485281068498073, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.12157564494882445, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.11553627315191917, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.875020100132327, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9211896613644528, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.895756646864818, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8093047245466802, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2609369103378718, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6045100559242578, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9605470717585474, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1864261492105694, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5508668624664589, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.015590540695360255, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7851539139695651, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6963672204631921, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7867227853305222, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8673111887586464, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7450376719504004, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9506853452783854, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6895734864037388, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.07485281068498073, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9421736195946727, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.18726098044767053, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.32521859800586, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.514904991946643, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8286294443999063, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3966582482313514, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1859676864306734, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1157638607776943, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5153133876184599, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1163361528548414, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5384009597423574, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.14523035711570798, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7851539139695651, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4704986056827245, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.576501537860251, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.584358960427728, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3934438002486035, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.0160232439785366, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5026822564285647, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7779664294050215, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.12157564494882445, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.18726098044767053, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.32521859800586, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9211896613644528, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.895756646864818, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5922235696631818, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1859676864306734, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.43802453025234767, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5153133876184599, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1864261492105694, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5508668624664589, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3671084889816031, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5101371497501792, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.34009415710515534, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.576501537860251, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8673111887586464, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.37176475853774227, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.0160232439785366, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.47779827138577957, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.07485281068498073, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.12157564494882445, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.18726098044767053, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.078407311399668, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9211896613644528, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.895756646864818, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5922235696631818, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1859676864306734, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.693074879117419, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5153133876184599, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.05624416577625624, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5508668624664589, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5626913190063437, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7033613441560553, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.34009415710515534, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.576501537860251, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6127799877337585, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.37176475853774227, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.0160232439785366, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0698658969750101, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.07485281068498073, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.12157564494882445, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.18726098044767053, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.32521859800586, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5284476009408912, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.895756646864818, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5922235696631818, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1859676864306734, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08181179918452686, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4107907221283257, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1864261492105694, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5508668624664589, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.20424125760999223, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7851539139695651, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1628164333912365, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.576501537860251, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8673111887586464, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.37176475853774227, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.0160232439785366, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0698658969750101, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.07485281068498073, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.12157564494882445, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.19036343605013084, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.032203250795087, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9211896613644528, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.895756646864818, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5922235696631818, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8033698007573381, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6045100559242578, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5153133876184599, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6536688550239027, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5508668624664589, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.14523035711570798, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7851539139695651, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5578038148890984, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.576501537860251, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8673111887586464, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.37176475853774227, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.0160232439785366, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0698658969750101, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.07485281068498073, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5633119607903917, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.11553627315191917, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.875020100132327, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7894802194185326, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8286294443999063, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1584986667971442, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.649395690627113, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9183627538940812, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9605470717585474, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1864261492105694, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.36492721015596086, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.31028044583367503, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7851539139695651, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8320573054466522, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7867227853305222, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.584358960427728, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.37176475853774227, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4821525631870867, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5026822564285647, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.579631355171184, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4631534060826601, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5968096671588157, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.694576960067466, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9115257571473938, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1703106874069484, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.732453253529977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7595137641775171, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7444443120145046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8171650530838627, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9815169060621673, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7349465066052989, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8413830999369847, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9369328523531855, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4993254428761387, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3800059832371616, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.8186373599872505, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5708969772387409, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.317210027500298, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6728914543505604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6615252180661713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5542423630237424, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5968096671588157, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.694576960067466, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0252392722388772, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1703106874069484, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.732453253529977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10088094125418035, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7444443120145046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.851042857175281, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9815169060621673, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6815831916270502, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8413830999369847, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5367328875995996, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4993254428761387, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3800059832371616, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7537696141211976, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5708969772387409, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.3522497245291447, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6728914543505604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6615252180661713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5542423630237424, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13762014155043878, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9293779487826384, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5494286140914595, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.48612259983726924, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.732453253529977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.38777951440538905, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.305527412373432, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8171650530838627, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.569739867390754, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.04504474797687463, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8413830999369847, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8146351311465198, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3985356472787334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3319135396598312, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.6529843302834606, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.576038439678913, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.317210027500298, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.366957111961511, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6615252180661713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5542423630237424, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.22837481775573387, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2210092246130003, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9115257571473938, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1703106874069484, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.041195516503679, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7381099159532537, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2896986343419754, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8171650530838627, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9815169060621673, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7349465066052989, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8413830999369847, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3630064664916233, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8197498596030308, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.179663135990211, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.8186373599872505, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.463560454433439, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.317210027500298, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.00270021951385635, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6615252180661713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5542423630237424, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5219203081864885, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.494016564235202, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.332580227561897, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.083093267610971, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.732453253529977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.13598317782301184, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4750578169898828, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8171650530838627, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9815169060621673, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5326998067592037, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.647611977557089, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9369328523531855, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7628713230587459, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3800059832371616, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.6529843302834606, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5708969772387409, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.317210027500298, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.29653506182219475, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6615252180661713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5542423630237424, enabled: true}
  - id: 9946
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
      - {innovation: 0, source: 0, target: 5, weight: -1.5968096671588157, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3573120655923996, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9115257571473938, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1409920888262386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.6862041830099446, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7381099159532537, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2896986343419754, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5195552609224945, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9815169060621673, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10243262990136065, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.580431992380274, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9369328523531855, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4516753928676054, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3800059832371616, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.534453921349501, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.0444540934207422, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.7880693182832226, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.00270021951385635, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6615252180661713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5542423630237424, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.189861687221646, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8151863655515392, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.332580227561897, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7379278682691262, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.732453253529977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.43715935732704003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7444443120145046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8171650530838627, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9876491419597069, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.04504474797687463, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8666894822251373, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9369328523531855, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1875805474703978, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3800059832371616, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.0419902554822054, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8686514777697065, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.317210027500298, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6728914543505604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5683736372039058, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7170824637537185, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5968096671588157, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1247139463623461, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4519446883423472, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1159349122875377, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.6862041830099446, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.11888506105193708, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7444443120145046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5821985257103959, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9815169060621673, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.30242483495900074, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8666894822251373, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9369328523531855, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9891307256738298, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3800059832371616, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.3485442356790966, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8686514777697065, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.6472867192807676, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.31855145384465905, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6615252180661713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4397929125753856, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5219203081864885, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.494016564235202, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.332580227561897, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7379278682691262, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2483024791971573, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.43715935732704003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4750578169898828, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5927129053229554, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9815169060621673, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.04504474797687463, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8413830999369847, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9369328523531855, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5954814211198995, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3800059832371616, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.13127722523397112, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5708969772387409, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.317210027500298, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6728914543505604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6615252180661713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.16658994506655633, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5968096671588157, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4204907750707807, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9115257571473938, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6482635599120394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.283099649063825, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7381099159532537, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5025944388994783, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1661447685470422, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.6355070540906307, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.30242483495900074, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5685042748185059, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9235587569493886, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.011206269926452, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3800059832371616, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.0301413935230124, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.055717126036366915, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.5854429236575704, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.31855145384465905, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.37854240198078937, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6071409121623277, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.573956904477918, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.694576960067466, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5425221697703787, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1703106874069484, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.732453253529977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.135951610404617, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.15815824645480636, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8171650530838627, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9815169060621673, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7349465066052989, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1970805428448947, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9571738257914363, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9464263264141609, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3800059832371616, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.8186373599872505, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5708969772387409, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.317210027500298, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6728914543505604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6615252180661713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4195007262986, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2175138724443721, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3544844382200087, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.16405647057482403, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6388009527663443, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.38872588355066484, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.4228214620385327, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1526303881731608, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.0048462668301985, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7321724995098502, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0768247949859995, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.44301857462414473, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.683017795566223, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5308452862654889, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.365953386385858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.9726849011631953, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.5367622619564694, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9807092089639626, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8601529183542751, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4211163918064837, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2287843327993895, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2175138724443721, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3544844382200087, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.16405647057482403, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6388009527663443, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.564035462536915, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.4228214620385327, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1526303881731608, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.0048462668301985, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7321724995098502, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0768247949859995, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.44301857462414473, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2713046938739751, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5308452862654889, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.365953386385858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.312341980097409, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.5367622619564694, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9807092089639626, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8601529183542751, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4211163918064837, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1191365502255877, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2175138724443721, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3544844382200087, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.16405647057482403, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6388009527663443, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.564035462536915, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3637525842134526, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9807990045561323, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.0048462668301985, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19688642432972991, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0768247949859995, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.44301857462414473, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.580437751385712, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5308452862654889, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.365953386385858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.89169561040805, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.5367622619564694, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2632112446890891, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8601529183542751, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4211163918064837, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2287843327993895, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2175138724443721, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3544844382200087, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.16405647057482403, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.04573703873203416, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1732136652339338, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.4228214620385327, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1526303881731608, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.0048462668301985, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7321724995098502, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0768247949859995, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.44301857462414473, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1898781398206848, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5308452862654889, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.365953386385858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.312341980097409, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.654773559193126, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9807092089639626, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8601529183542751, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4211163918064837, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.505727854930758, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9836036319395225, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.41709646360244396, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9707680806772336, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.624008313857537, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0830739241847427, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7783112702730125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3858547713071041, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2942688923441716, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.8976402475772534, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.04255025995691253, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26272070397579617, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2680358824312914, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.31760549210691585, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3196800540660139, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9334098125868519, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.41987753798960303, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5442657202840876, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.6931778765980185, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.34336336201447315, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8481503168993041, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9472774122219811, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7925124727715971, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9973339490309467, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4072886342819045, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5340582428516222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4451642706355146, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3858547713071041, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.25044694713662, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.0133313510546147, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2469691285889066, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.12541724986040087, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7841621645742698, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7361221642391997, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5478285470993, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7832352548550655, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7162409667586401, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5442657202840876, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.7100199015080984, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.241259629356517, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0460307290919637, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.10771516459790356, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.41709646360244396, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3802877167554968, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5322000525166528, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8699682466876966, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4451642706355146, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2125296370197191, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.815275109165552, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.0133313510546147, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3529902614044569, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.12541724986040087, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7841621645742698, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7361221642391997, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5478285470993, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7832352548550655, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.18920940839677017, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5442657202840876, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.7100199015080984, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8658976860687413, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.20455661796355035, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3837455037118092, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3317695249660049, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7950961388403048, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2284949921881736, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8431664876534852, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2984124467682292, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.111179251566079, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.37907718954864, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7886159106113049, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9425071664360472, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1864317233216244, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.831658775911143, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9866846619194082, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6152674148187192, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.096966956194256, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.435197829428537, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.811908108890749, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.0990494559826756, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.35321822031903916, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3295556683776191, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3837455037118092, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1585358964921477, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7950961388403048, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4043105167364014, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8431664876534852, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2984124467682292, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.111179251566079, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.37907718954864, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7886159106113049, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9425071664360472, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1864317233216244, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.610752756379748, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8112839199695103, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6152674148187192, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.501925638672965, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.435197829428537, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.838193637650434, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.717231561609176, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.45605365502678286, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15043708771354258, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3837455037118092, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.918474778619895, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.826339723198051, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.20356000032558597, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8431664876534852, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8963142075571975, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2388790416949433, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.523605869507307, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7886159106113049, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9425071664360472, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1864317233216244, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.831658775911143, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8112839199695103, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6152674148187192, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.096966956194256, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.435197829428537, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.838193637650434, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3036520507776688, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.45605365502678286, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7876856019461005, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.17073217348711, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4474229561783454, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8412960272260412, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5714836637985027, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.094032188848601, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9293211325430688, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.820708326643173, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4046744693335468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.210407125453184, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3265023499883886, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08571817571609386, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3747464686103112, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5947085167922218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6152674148187192, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.403906077360517, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.0662876089356947, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.833403932418348, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4420205205608996, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0251923372128173, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2916400521762208, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.885073910326504, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4474229561783454, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9935203821885146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.48197310739928867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2616084249584945, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6211709415547593, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.820708326643173, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4046744693335468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.6412913290584257, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3563527046951247, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.37369273154529226, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5653861496758352, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4594220115055786, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.811483284905337, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.403906077360517, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.435197829428537, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.833403932418348, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4420205205608996, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0251923372128173, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2916400521762208, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5531101009299029, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4474229561783454, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9935203821885146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5714836637985027, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2616084249584945, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6211709415547593, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2505186344212038, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4046744693335468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.160181041195539, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9008328213546616, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9482123336215451, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.687564558324469, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5947085167922218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6207178559193436, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.8864794863166185, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.435197829428537, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0291354347220962, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4420205205608996, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4198140498641503, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2916400521762208, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.885073910326504, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.621800985820723, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9935203821885146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5714836637985027, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9344462390064158, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6211709415547593, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6304469680117614, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.0480116292318602, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.210407125453184, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3265023499883886, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9482123336215451, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6958609443894397, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.31065007554094, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6152674148187192, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.403906077360517, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3416705464729692, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2985637665353016, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4420205205608996, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0251923372128173, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2916400521762208, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.885073910326504, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0114811709672469, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9935203821885146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8775074976869301, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3380116881570505, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6211709415547593, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.820708326643173, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4046744693335468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.210407125453184, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.610680033980836, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9482123336215451, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3747464686103112, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5947085167922218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6152674148187192, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.680319933929925, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.435197829428537, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.833403932418348, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4420205205608996, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0251923372128173, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0781101638482475, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.885073910326504, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4474229561783454, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9935203821885146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5714836637985027, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3585363866803046, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6211709415547593, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.820708326643173, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4046744693335468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.210407125453184, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3265023499883886, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6833964819525495, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3747464686103112, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5906207038865954, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6152674148187192, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.403906077360517, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.7781199389629334, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6799944902031806, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.896901873482216, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0251923372128173, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2916400521762208, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.885073910326504, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4474229561783454, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9935203821885146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5714836637985027, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4570837223727442, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6211709415547593, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3270596819951104, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4046744693335468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.210407125453184, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5276381960727492, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9482123336215451, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3747464686103112, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5947085167922218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6152674148187192, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.403906077360517, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.803498908476271, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.833403932418348, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4420205205608996, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0251923372128173, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2916400521762208, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.885073910326504, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4474229561783454, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7869690836428794, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5714836637985027, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2616084249584945, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8389543516473261, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.820708326643173, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4046744693335468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.210407125453184, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5114348524970342, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9482123336215451, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3747464686103112, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5947085167922218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2642447114254756, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.403906077360517, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.448275830569516, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.833403932418348, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4420205205608996, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0251923372128173, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2916400521762208, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6614043827935023, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4474229561783454, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.552481706834934, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5714836637985027, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2616084249584945, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5682387475070207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.820708326643173, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4046744693335468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.210407125453184, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3265023499883886, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9482123336215451, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3747464686103112, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5947085167922218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6152674148187192, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.403906077360517, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.435197829428537, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7723492789122032, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4420205205608996, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0251923372128173, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2916400521762208, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.885073910326504, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6011466272180561, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9935203821885146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.01183080234104561, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2616084249584945, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.1693616421883073, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3457255050538751, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4046744693335468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.210407125453184, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3265023499883886, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9482123336215451, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.6582740735041535, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5947085167922218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6152674148187192, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.403906077360517, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.435197829428537, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.833403932418348, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6706725970799836, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0251923372128173, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2916400521762208, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18636001938007696, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4474229561783454, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9935203821885146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5714836637985027, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8723383814003256, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3925606476167895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.820708326643173, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4046744693335468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.210407125453184, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3265023499883886, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.16291013445540892, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3747464686103112, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5947085167922218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6152674148187192, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.403906077360517, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.435197829428537, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.833403932418348, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.52377718245654, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0251923372128173, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.025184375862671, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3780199378698458, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4474229561783454, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9935203821885146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5714836637985027, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2616084249584945, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6211709415547593, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.820708326643173, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4046744693335468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5708404279185395, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3265023499883886, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9482123336215451, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3747464686103112, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.33955028133841436, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6152674148187192, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.403906077360517, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.435197829428537, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.833403932418348, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.47701975668371976, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0251923372128173, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2916400521762208, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.010330165513491085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4474229561783454, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4077322258852758, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5714836637985027, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2616084249584945, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6211709415547593, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.820708326643173, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3874030002859257, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.0195446093621543, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3265023499883886, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9482123336215451, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3014224639155618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5947085167922218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6152674148187192, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.403906077360517, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3615884562982725, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.833403932418348, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9718399808753784, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0251923372128173, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2916400521762208, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.885073910326504, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4474229561783454, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9935203821885146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.030745055236506724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2616084249584945, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6211709415547593, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.644669697253224, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4046744693335468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.210407125453184, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3265023499883886, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9482123336215451, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.0720134244247577, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5947085167922218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6152674148187192, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.403906077360517, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.435197829428537, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.833403932418348, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4420205205608996, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0251923372128173, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2916400521762208, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.885073910326504, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4474229561783454, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3095140739718041, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5714836637985027, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2616084249584945, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6211709415547593, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.820708326643173, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.23535333102383205, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.210407125453184, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3265023499883886, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3453825674085542, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3747464686103112, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8332560695024837, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6152674148187192, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.403906077360517, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.435197829428537, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7350708074560478, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4420205205608996, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0251923372128173, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4367868414422316, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.885073910326504, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4474229561783454, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8850358926284225, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5714836637985027, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2616084249584945, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6211709415547593, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.820708326643173, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5477827583896563, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.77256976706747, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3265023499883886, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9482123336215451, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3747464686103112, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5947085167922218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6152674148187192, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.515912845600826, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.435197829428537, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.833403932418348, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4420205205608996, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0251923372128173, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.523563974436726, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.885073910326504, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8636366010964908, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9935203821885146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5714836637985027, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2616084249584945, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.770872759636536, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.820708326643173, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4046744693335468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.210407125453184, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3265023499883886, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5602367820504128, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3747464686103112, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1901516394506082, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5136420822970589, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.403906077360517, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.435197829428537, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.833403932418348, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4420205205608996, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0251923372128173, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2916400521762208, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.885073910326504, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.199574636870242, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.34746650771127907, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5714836637985027, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1566404962579586, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6211709415547593, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.820708326643173, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4046744693335468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.210407125453184, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2435841675776604, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1106733982958579, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5473087104319554, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5947085167922218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6152674148187192, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.403906077360517, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.435197829428537, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.833403932418348, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4420205205608996, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2704840854836776, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7468782610258137, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.885073910326504, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4474229561783454, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9935203821885146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5714836637985027, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2616084249584945, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6211709415547593, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.237685391966442, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4046744693335468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.210407125453184, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3265023499883886, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9482123336215451, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3747464686103112, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.23686491066426252, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.58893840728911, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.143279895512431, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3023580098276075, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.833403932418348, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.648435998240992, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0251923372128173, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2916400521762208, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.885073910326504, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4959837748136142, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.389492751079199, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5714836637985027, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3229045562239954, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6211709415547593, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.42872523960023745, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4046744693335468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8206377615675478, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3265023499883886, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.00827351687532607, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3747464686103112, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5947085167922218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6152674148187192, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.403906077360517, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.435197829428537, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.833403932418348, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4420205205608996, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.9760157558404967, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2916400521762208, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.885073910326504, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4474229561783454, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7368454373178683, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5714836637985027, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2616084249584945, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6211709415547593, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8108827355938261, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.25377013714372887, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.210407125453184, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3265023499883886, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9482123336215451, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3747464686103112, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5947085167922218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2082168533318953, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.9286790288671263, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.435197829428537, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.833403932418348, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4420205205608996, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0251923372128173, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5702324237083034, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.885073910326504, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5088818932777126, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9935203821885146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2022033288394485, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2616084249584945, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3305255695967693, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.820708326643173, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4046744693335468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.210407125453184, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0410587023838576, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0528419373552955, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3747464686103112, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5947085167922218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6152674148187192, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.403906077360517, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3964249905438595, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.833403932418348, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9458928904993547, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9509194203835245, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2329782743847133, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.885073910326504, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4474229561783454, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9935203821885146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5714836637985027, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2616084249584945, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8495506920787257, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.820708326643173, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4046744693335468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.210407125453184, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.855896898627726, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.10047163019583172, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3747464686103112, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5947085167922218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6528362831469015, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.403906077360517, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.435197829428537, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.833403932418348, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4727738044168792, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0251923372128173, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2916400521762208, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.885073910326504, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0913277057196071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9935203821885146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5714836637985027, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9943091855420464, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1272030012049057, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.820708326643173, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.08644673615167353, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.210407125453184, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3265023499883886, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9482123336215451, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.292057312922287, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.73931206697212, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.241606478256157, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.403906077360517, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.435197829428537, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.833403932418348, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9897949988115842, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8517697543208955, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2916400521762208, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.885073910326504, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4474229561783454, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9935203821885146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2629894592814788, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2616084249584945, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6211709415547593, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2583163376854185, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8286832950717105, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.270083364767839, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2524692038241898, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9792782915236802, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3747464686103112, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9923152286144994, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6152674148187192, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.403906077360517, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.435197829428537, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5200293176408453, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4420205205608996, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0251923372128173, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0554680133191234, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0517551367727054, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1809079173555554, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9935203821885146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8184373553973792, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2616084249584945, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7723607270661035, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.820708326643173, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4046744693335468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.210407125453184, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3265023499883886, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2382430238519389, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3747464686103112, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5947085167922218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6152674148187192, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.403906077360517, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.0887535075474184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.833403932418348, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4420205205608996, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0251923372128173, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2916400521762208, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4011806482534184, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4474229561783454, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9935203821885146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5714836637985027, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2616084249584945, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3701488581124648, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.820708326643173, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4046744693335468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.210407125453184, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3265023499883886, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9482123336215451, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2521574820546828, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.617911473288821, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6152674148187192, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.403906077360517, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.435197829428537, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.833403932418348, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4420205205608996, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0251923372128173, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2916400521762208, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9491117818869939, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4474229561783454, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0480176708030775, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5714836637985027, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2616084249584945, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6211709415547593, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3953533631473558, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4741080306734685, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1681036516189356, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3265023499883886, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9482123336215451, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3747464686103112, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.255482557950487, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6152674148187192, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.36534344802655, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.435197829428537, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.833403932418348, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0521823510477573, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0251923372128173, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2916400521762208, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5592530049264064, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.977747210770636, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9935203821885146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5714836637985027, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2616084249584945, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6211709415547593, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.820708326643173, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4046744693335468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4663751545166943, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4855953109689495, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9482123336215451, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3747464686103112, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5947085167922218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6152674148187192, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.403906077360517, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.435197829428537, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.833403932418348, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.03287545038790829, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0251923372128173, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2916400521762208, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.885073910326504, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4474229561783454, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9935203821885146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.448961055994819, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.487101020450197, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.0421078452244834, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.820708326643173, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4046744693335468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.23664098483236, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3265023499883886, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6665513427233505, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4919449477228948, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2600370998732693, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2204705823939017, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.403906077360517, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.30992249816981166, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6233669089482876, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.1968381862686486, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0251923372128173, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2916400521762208, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.885073910326504, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2723828935648551, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9935203821885146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5714836637985027, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.44175519946797115, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6211709415547593, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5921775609864914, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9039339468104717, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.210407125453184, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3265023499883886, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9482123336215451, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3747464686103112, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.06962667708185011, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6152674148187192, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.891723961912285, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.54483918124735, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6294533341322595, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.072938760055536, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0251923372128173, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2916400521762208, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.885073910326504, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.172073127487027, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0784551320577438, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8525858588090691, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.082559614990547, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6211709415547593, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.820708326643173, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4046744693335468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.210407125453184, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3265023499883886, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9482123336215451, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3747464686103112, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8587876991137386, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6152674148187192, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.403906077360517, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.644339995695628, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.833403932418348, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4420205205608996, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0251923372128173, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2916400521762208, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.885073910326504, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4474229561783454, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9935203821885146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1754988677579879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2616084249584945, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6211709415547593, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.820708326643173, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4046744693335468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.210407125453184, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3265023499883886, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3999706583702497, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3747464686103112, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5947085167922218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8663424771785955, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.403906077360517, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.435197829428537, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5303089301662316, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4420205205608996, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.098957973944355, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6146818621484801, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.885073910326504, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.01310287786893, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9935203821885146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9539079030679969, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2616084249584945, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6211709415547593, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.820708326643173, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4046744693335468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.210407125453184, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.881708973969709, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9482123336215451, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4617441922113203, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5947085167922218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6152674148187192, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.403906077360517, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.435197829428537, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7045641226401271, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4420205205608996, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0251923372128173, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9192734669321243, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.885073910326504, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4474229561783454, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9935203821885146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.00711818169781786, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0300186456786693, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6211709415547593, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.820708326643173, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.296705744465028, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.210407125453184, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3265023499883886, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9482123336215451, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3747464686103112, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5947085167922218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4629947534967223, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.403906077360517, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.435197829428537, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.09815485607850194, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4420205205608996, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9627705992946739, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2916400521762208, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.885073910326504, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4474229561783454, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9935203821885146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5714836637985027, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2616084249584945, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1228336767211125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.820708326643173, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1765672097951858, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.210407125453184, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3265023499883886, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9482123336215451, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3747464686103112, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5947085167922218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6152674148187192, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.403906077360517, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.435197829428537, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.833403932418348, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4420205205608996, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0251923372128173, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2916400521762208, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.885073910326504, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6645702739105679, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9935203821885146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5714836637985027, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5068973621753976, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6211709415547593, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.820708326643173, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4046744693335468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.210407125453184, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3265023499883886, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0978418500262492, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3747464686103112, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5947085167922218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6152674148187192, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.403906077360517, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.435197829428537, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.08720208351911884, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9316300449478565, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0251923372128173, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5989592161390638, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.15072822871783553, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4474229561783454, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5337830967936168, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5714836637985027, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6847959195222642, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6211709415547593, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.820708326643173, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4046744693335468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.210407125453184, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3265023499883886, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9482123336215451, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8120457206115588, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5947085167922218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6152674148187192, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.403906077360517, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.895219679484141, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.833403932418348, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4420205205608996, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8273264840393664, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2916400521762208, enabled: true}
species:
  - id: 49
    best_fitness: 10
    last_improved: 51
    created: 34
    members: [9900, 9901, 9903, 9904, 9905, 9906, 9907, 9908, 9909, 9910]
    representative:
      id: 9806
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.6666351520148945, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.4140905011893832, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.1414741519562155, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.45703193819325716, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.9797159334549159, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.07135994348314995, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.5602340477717873, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.44247082439485486, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.3714692662284266, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.36912697853950927, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.5348444617991381, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.887425259931258, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.37094268743970127, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.1598811083321015, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.0683471994507974, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.2799466626863153, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.9420415338899482, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.8357661822553472, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.6946102102031446, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.6438287782349086, enabled: true}
  - id: 79
    best_fitness: 10
    last_improved: 94
    created: 54
    members: [9911, 9912, 9913, 9914, 9915, 9916, 9956, 9958]
    representative:
      id: 9821
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.12809101898819075, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.28020436740634025, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.0652617256826917, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.5322000525166528, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.145644251957608, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.5454730437784255, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.11393685193174824, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.895143148113609, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.6244483814521042, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.2469691285889066, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.015109347097553155, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.6115401434010318, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.3390506382598253, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.7753696049072405, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.336748177718171, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.49837521712485733, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.8752873213659791, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.2024967591600999, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.6480434942177057, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.04946070966678946, enabled: true}
  - id: 88
    best_fitness: 9.998453821812262
    last_improved: 85
    created: 57
    members: [9917, 9918, 9920, 9921, 9923, 9924, 9959, 9960, 9961]
    representative:
      id: 9845
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.3837455037118092, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.9141739026095466, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.6286546493376868, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.2284949921881736, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.2616084249584945, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.8253222046985922, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.142673007151574, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -3.37907718954864, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.2038853031302994, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -3.1369071427143673, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.9482123336215451, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.21467666890594717, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.5947085167922218, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.0344927940086288, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -3.9675472553537383, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.04365574084192994, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.2268013680163374, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.3781326966432683, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.6086769286836438, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.7225497130937493, enabled: true}
  - id: 94
    best_fitness: 10
    last_improved: 87
    created: 62
    members: [9925, 9926, 9927, 9928, 9929]
    representative:
      id: 9851
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.9728425812026786, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.8819594286025305, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.7887616469105722, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.084517623528399, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.1607838858910315, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.19851919392028955, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.94815022813484, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.8568499507995254, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.7365349269453789, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.1037889358327642, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.7750991287714891, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.9901341664820202, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.7995629255772039, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.9747344366486665, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.9745864887881714, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.37289083738624873, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 2.204222991787461, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.2487866774316313, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.19810306397362826, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.1168101219085386, enabled: true}
  - id: 102
    best_fitness: 8.375803246125079
    last_improved: 94
    created: 68
    members: [9930, 9931, 9932, 9933, 9934, 9935, 9936, 9937, 9938, 9939, 9940]
    representative:
      id: 9862
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.18726098044767053, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.4406332979375875, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.9211896613644528, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.3261186139718053, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.1282515942356117, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.1859676864306734, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.0060687839502842, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.5153133876184599, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.1864261492105694, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.5508668624664589, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.6167622537950062, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.7851539139695651, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.34009415710515534, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.576501537860251, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.8673111887586464, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.37176475853774227, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 2.059261791848757, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.0698658969750101, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.28036454214363105, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.12157564494882445, enabled: true}
  - id: 103
    best_fitness: 10
    last_improved: 85
    created: 69
    members: [9941, 9942, 9943, 9944, 9945, 9946, 9947, 9948, 9949, 9950, 9951]
    representative:
      id: 9872
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.5968096671588157, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.694576960067466, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.9115257571473938, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.1409920888262386, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 3.732453253529977, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.5656234210084143, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.231562082584098, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.5195552609224945, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.9815169060621673, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.5848592014276675, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.8413830999369847, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.4420947442937943, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.185951117598259, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.3800059832371616, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.8186373599872505, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.9597061297850993, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 2.317210027500298, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.06470411538925691, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.6615252180661713, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.5542423630237424, enabled: true}
  - id: 130
    best_fitness: 4.384477709312837
    last_improved: 91
    created: 90
    members: [9952, 9953, 9954, 9955]
    representative:
      id: 9881
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.2175138724443721, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.3544844382200087, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.16405647057482403, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.6388009527663443, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.564035462536915, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.4228214620385327, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.1526303881731608, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -3.0048462668301985, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.7321724995098502, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.0768247949859995, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.44301857462414473, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.580437751385712, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.5308452862654889, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.365953386385858, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -4.312341980097409, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -2.5367622619564694, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.9807092089639626, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.8601529183542751, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.4211163918064837, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.2287843327993895, enabled: true}
  - id: 135
    best_fitness: 6.378048138458332
    last_improved: 97
    created: 95
    members: [9919, 9922]
    representative:
      id: 9888
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.0578274992746506, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.9141739026095466, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.1641707147148392, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.7231484188573237, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.9076342226808686, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.0047026970994941, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.7245052271390184, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.2676849002850379, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.1313083667973096, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.9397914177988514, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.7405308368760851, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.12449113570193032, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 2.2624913969102898, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.5143239527515924, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.9902511802572291, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.12847457355452607, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.833403932418348, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.9180684283015973, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.5686526275635089, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.5576852972150053, enabled: true}
  - id: 137
    best_fitness: 0
    last_improved: 98
    created: 98
    members: [9957]
    representative:
      id: 9834
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.12809101898819075, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.41709646360244396, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.9707680806772336, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.37953728516282237, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.145644251957608, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.5454730437784255, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.3858547713071041, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.815275109165552, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -3.0133313510546147, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.2469691285889066, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.015109347097553155, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.7841621645742698, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.1384316345520977, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.6209781629029296, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.7832352548550655, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.0775499374864754, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.5442657202840876, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.103205089672631, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.241259629356517, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.005576505796589637, enabled: true}
  - id: 140
    best_fitness: 0
    last_improved: 98
    created: 98
    members: [9983]
    representative:
      id: 9839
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
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.0578274992746506, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.1644681817167415, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.6286546493376868, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.591094362306776, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.2616084249584945, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.127338146435928, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.9866341830112126, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -3.0839994936818593, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.2038853031302994, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.19056767037451716, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.0618740168765322, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.6406212485561356, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.5947085167922218, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.6152674148187192, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -3.9675472553537383, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -2.435197829428537, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.845411595573366, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.1172912406296498, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.8831390455839674, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.6176796095218824, enabled: true}
  - id: 141
    best_fitness: 10
    last_improved: 98
    created: 98
    members: [9962, 9963, 9964, 9965, 9966, 9967, 9968, 9969, 9970, 9971, 9972, 9973, 9974, 9975, 9976, 9977, 9978, 9979, 9980, 9981, 9982, 9984, 9985, 9986, 9987, 9988, 9989, 9990, 9991, 9992, 9993, 9994, 9995, 9996, 9997, 9998, 9999]
    representative:
      id: 9840
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.885073910326504, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.4474229561783454, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.9935203821885146, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.5714836637985027, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.2616084249584945, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.6211709415547593, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.820708326643173, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.4046744693335468, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.210407125453184, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.3265023499883886, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.9482123336215451, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.3747464686103112, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.5947085167922218, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.6152674148187192, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -4.403906077360517, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -2.435197829428537, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.833403932418348, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.4420205205608996, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.0251923372128173, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.2916400521762208, enabled: true}
  - id: 142
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9902]
    representative:
      id: 9902
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.5548321172574375, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.7175425754720348, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.1743226880591386, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.1671113111048773, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.0841306268922217, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.8576553899377349, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.5602340477717873, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.20364442290712448, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.7524651252172683, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.9478399267563087, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.000500000257879, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.34866558069310005, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.6561282366876315, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.1074982276767944, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.23404342400842104, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -2.010805993877182, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.2893833823401204, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.0812982776040456, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.458275307305622, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.6543506964638358, enabled: true}
champion:
  fitness: 10
  generation: 5
  genome:
    id: 507
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6666351520148945, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4140905011893832, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8771771726199744, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2911587683012993, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0841306268922217, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07135994348314995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.29086178142820107, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44247082439485486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3714692662284266, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08220416591684554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5348444617991381, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6652555516383676, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.880735063769837, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2277537044150919, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.23404342400842104, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.056837585554913916, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.0919724041549595, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4154660064778316, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.18435591325977047, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6435407974818539, enabled: true}
history:
  - [0, 4.380293030791585, 0.06048138854321512, 0.4646087837499544, 0, 67, 5, 6, 20, 0]
  - [1, 8.990235977531974, 0.18572125769855818, 1.036932907856996, 0, 181, 8, 6, 20, 0]
  - [2, 8.990235977531974, 0.15646254810993684, 0.9985105113523293, 0, 200, 6, 6, 20, 0]
  - [3, 8.990235977531974, 0.3574284992746945, 1.2393665759752386, 0, 300, 2, 6, 20, 0]
  - [4, 8.990235977531974, 0.3171551516913881, 1.2296743438371245, 0, 400, 3, 6, 20, 0]
  - [5, 10, 2.1884688397926566, 3.2791673809273627, 0, 507, 3, 6, 20, 0]
  - [6, 10, 2.0701490003859027, 3.159473243111758, 0, 600, 2, 6, 20, 0]
  - [7, 10, 1.942565748716231, 2.9412044006188522, 0, 700, 1, 6, 20, 0]
  - [8, 10, 1.1897259338090433, 2.031092796406121, 0, 800, 1, 6, 20, 0]
  - [9, 10, 1.074414782150366, 1.9465408129776214, 0, 900, 1, 6, 20, 0]
  - [10, 10, 1.6507670591443702, 2.6624604422196154, 0, 1000, 2, 6, 20, 0]
  - [11, 10, 1.1666079454291869, 1.995743899600677, 0, 1100, 3, 6, 20, 0]
  - [12, 10, 1.2962003560499624, 2.073260724253698, 0, 1200, 2, 6, 20, 0]
  - [13, 10, 0.7620723613803765, 1.6433681637538338, 0, 1300, 5, 6, 20, 0]
  - [14, 10, 1.2743386226734508, 2.0400891763501905, 0, 1400, 1, 6, 20.01, 0.01]
  - [15, 10, 1.3961115230575192, 2.0809864644680016, 0, 1500, 4, 6, 20, 0]
  - [16, 10, 1.272498063611532, 2.2670334767918865, 0, 1600, 4, 6, 20, 0]
  - [17, 10, 1.5543361738218118, 2.421224651046605, 0, 1700, 5, 6, 20, 0]
  - [18, 10, 1.318386792949855, 2.150486859487619, 0, 1800, 10, 6, 20, 0]
  - [19, 10, 1.5320252231019165, 2.3164055124233776, 0, 1900, 5, 6, 20, 0]
  - [20, 10, 1.9454029851632881, 2.7180121340307544, 0, 2049, 6, 6, 20, 0]
  - [21, 10, 1.6127506038609973, 2.570034334846094, 0, 2100, 7, 6, 20, 0]
  - [22, 10, 2.1313650674314464, 2.8888134215188677, 0, 2200, 10, 6, 20, 0]
  - [23, 10, 1.8907597878248816, 3.077411331520197, 0, 2300, 6, 6, 20.01, 0.01]
  - [24, 10, 2.1421624674665374, 2.844696203625163, 0, 2400, 6, 6, 20, 0]
  - [25, 10, 1.7128619593258734, 2.785150354922934, 0, 2500, 6, 6, 20, 0]
  - [26, 10, 1.4474055282021467, 2.678277567964446, 0, 2600, 5, 6, 20, 0]
  - [27, 10, 1.6103655515088746, 2.578490332409447, 0, 2700, 7, 6, 20, 0]
  - [28, 10, 2.4160984074215244, 3.1164917182746072, 0, 2800, 6, 6, 20, 0]
  - [29, 10, 1.668063990728114, 2.806520545448242, 0, 2900, 5, 6, 20, 0]
  - [30, 10, 1.3254448470173068, 2.2826072243964575, 0, 3000, 7, 6, 20, 0]
  - [31, 10, 1.1490265288157642, 2.2396387056642664, 0, 3100, 5, 6, 20, 0]
  - [32, 10, 1.6577906697633538, 2.5404118973702046, 0, 3200, 7, 6, 20, 0]
  - [33, 10, 1.6543085641360287, 2.7798337263074933, 0, 3300, 8, 6, 20, 0]
  - [34, 10, 1.9211358596259138, 2.678963075189634, 0, 3400, 9, 6, 20, 0]
  - [35, 10, 1.4587760054222958, 2.133806683119667, 0, 3500, 10, 6, 20, 0]
  - [36, 10, 1.6572850223494404, 2.5244677984989377, 0, 3600, 6, 6, 20, 0]
  - [37, 10, 1.6924759107081047, 2.358861604349646, 0, 3700, 7, 6, 20, 0]
  - [38, 10, 1.74446324352005, 2.3469273527010306, 0, 3800, 6, 6, 20, 0]
  - [39, 10, 1.248973411155607, 2.149291809102426, 0, 3900, 7, 6, 20, 0]
  - [40, 10, 1.612508301591399, 2.30151914622234, 0, 4000, 6, 6, 20, 0]
  - [41, 10, 1.6038873249407062, 2.651768244474865, 0, 4100, 7, 6, 20, 0]
  - [42, 10, 1.7806592677924815, 2.6575018894445765, 0, 4200, 6, 6, 20, 0]
  - [43, 10, 1.9597518188305616, 2.6828589863693666, 0, 4341, 6, 6, 20, 0]
  - [44, 10, 1.6801733782726358, 2.350132862586087, 0, 4437, 8, 6, 20, 0]
  - [45, 10, 1.6854096313066538, 2.605050816041284, 0, 4534, 9, 6, 20, 0]
  - [46, 10, 1.327140355371405, 2.3030723772365596, 0, 4627, 9, 6, 20, 0]
  - [47, 10, 1.741251654037591, 2.4916222645258546, 0, 4727, 9, 6, 20, 0]
  - [48, 10, 1.853791606767729, 2.9690054867205715, 0, 4834, 6, 6, 20, 0]
  - [49, 10, 1.6602054141231912, 2.8108571559582, 0, 4974, 9, 6, 20.01, 0.01]
  - [50, 10, 1.6321653930158748, 2.547727223254533, 0, 5074, 7, 6, 20, 0]
  - [51, 10, 1.4469990667867334, 2.4726606600023224, 0, 5155, 8, 6, 20, 0]
  - [52, 10, 1.6812672299312457, 2.8704505898955888, 0, 5209, 11, 6, 20, 0]
  - [53, 10, 2.2649982911701785, 2.922014717308652, 0, 5307, 6, 6, 20, 0]
  - [54, 10, 1.5928013976410298, 2.6721409593790195, 0, 5417, 6, 6, 20, 0]
  - [55, 10, 1.4131824081766564, 2.510458226443704, 0, 5516, 8, 6, 20, 0]
  - [56, 10, 1.5910557144828354, 2.753117249226602, 0, 5610, 12, 6, 20, 0]
  - [57, 10, 2.034235126515537, 2.9618023761287344, 0, 5707, 10, 6, 20, 0]
  - [58, 10, 1.725035590845352, 2.7392505154350375, 0, 5814, 9, 6, 20, 0]
  - [59, 10, 1.8469364250862503, 2.7948489640841827, 0, 5917, 8, 6, 20, 0]
  - [60, 10, 2.1457753852490997, 2.8420097622952754, 0, 6011, 8, 6, 20, 0]
  - [61, 10, 1.9612667397872194, 2.723849941266711, 0, 6112, 8, 6, 20, 0]
  - [62, 10, 2.018269438983208, 2.825477807673021, 0, 6213, 10, 6, 20, 0]
  - [63, 10, 1.9477227960344232, 2.591493077364738, 0, 6306, 8, 6, 20, 0]
  - [64, 10, 2.310887425813693, 3.1041709510180437, 0, 6416, 10, 6, 20, 0]
  - [65, 10, 2.304736189514264, 2.8020207901794087, 0, 6500, 9, 6, 20, 0]
  - [66, 10, 2.3841846213731968, 3.1075594797368145, 0, 6600, 8, 6, 20, 0]
  - [67, 10, 2.3069925440490042, 3.030799594212085, 0, 6700, 10, 6, 20, 0]
  - [68, 10, 2.3626578518254315, 2.890077587235442, 0, 6800, 8, 6, 20, 0]
  - [69, 10, 2.1116864805356, 2.906724582755892, 0, 6900, 10, 6, 20, 0]
  - [70, 10, 2.187068648488989, 2.937571412854044, 0, 7000, 11, 6, 20, 0]
  - [71, 10, 2.6964477246653415, 2.9390789322275386, 0, 7100, 8, 6, 20, 0]
  - [72, 10, 2.33228676424131, 2.940517232116296, 0, 7200, 8, 6, 20, 0]
  - [73, 10, 2.375774677846121, 3.1574004197647723, 0, 7300, 9, 6, 20, 0]
  - [74, 10, 2.1072466205308724, 2.979682205588524, 0, 7400, 9, 6, 20, 0]
  - [75, 10, 1.7680106771517423, 2.7618186129694293, 0, 7500, 10, 6, 20, 0]
  - [76, 10, 1.8816410104775778, 2.5837896919338705, 0, 7600, 10, 6, 20, 0]
  - [77, 10, 1.6546031242585295, 2.5064929114908385, 0, 7700, 10, 6, 20, 0]
  - [78, 10, 1.764436115866979, 2.705960000473708, 0, 7800, 10, 6, 20, 0]
  - [79, 10, 1.852565264362778, 2.7278174022294173, 0, 7900, 11, 6, 20.01, 0.01]
  - [80, 10, 1.4501604496424603, 2.5993848903950205, 0, 8000, 7, 6, 20, 0]
  - [81, 10, 2.1481403893481685, 2.735358176313751, 0, 8100, 8, 6, 20, 0]
  - [82, 10, 2.0190407244439212, 2.7216658646893794, 0, 8200, 8, 6, 20, 0]
  - [83, 10, 1.8373362413597303, 2.705403377326453, 0, 8300, 8, 6, 20, 0]
  - [84, 10, 1.8506755269086481, 2.758805829665829, 0, 8400, 12, 6, 20, 0]
  - [85, 10, 2.114124548469418, 3.0493763907860445, 0, 8500, 9, 6, 20, 0]
  - [86, 10, 1.6965828739679145, 2.8480195207264924, 0, 8600, 11, 6, 20, 0]
  - [87, 10, 2.4707600652778106, 2.9218801878623606, 0, 8700, 10, 6, 20, 0]
  - [88, 10, 2.4301810916493802, 3.0355381579832583, 0, 8800, 8, 6, 20, 0]
  - [89, 10, 2.07839979583723, 3.0131992180069673, 0, 8900, 7, 6, 20, 0]
  - [90, 10, 1.9915863224133015, 2.87374377996253, 0, 9000, 9, 6, 20, 0]
  - [91, 10, 1.9902801960918624, 2.924440957290899, 0, 9100, 8, 6, 20, 0]
  - [92, 10, 2.050413041628123, 2.9855465824789342, 0, 9200, 8, 6, 20, 0]
  - [93, 10, 1.829829430508045, 2.7566656282572404, 0, 9300, 10, 6, 20, 0]
  - [94, 10, 2.1845208214228142, 3.002552288405714, 0, 9400, 8, 6, 20, 0]
  - [95, 10, 2.1982360915342714, 2.9478616496974075, 0, 9500, 9, 6, 20, 0]
  - [96, 10, 2.018037188270082, 2.9040605130106427, 0, 9600, 10, 6, 20, 0]
  - [97, 10, 2.415252771668906, 3.058164601774804, 0, 9700, 9, 6, 20, 0]
  - [98, 10, 2.083032134194665, 3.1155249486824608, 0, 9800, 14, 6, 20, 0]
# checksum fnv1a64 d741f13aa92c1161
