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

rng: 18031554411712967768 7175466907395516982 6940990989744592713 924849777668262196 5817229122366066513 230557291522685735 15453100053628938754 12645720341315561860 9630306340739787695 16990994293375868228 853652013479744453 942729370064599515 16942471727256483634 8603155037834048208 17149034591409243045 9017500938666248683 8671863612921333566 16521364799949361657 1420541916790023034 16643015747390153128 5752531552176685660 4959488244099816189 1392066918237920103 6741447016151339839 6259768315662927268 10729222446524325288 16764573931285675753 4718728911309213791 7512191068786168089 5427326780601892325 12725683660164660638 11932832531515973479 2731700554419421833 6791591566311142790 1585288919578750062 3699062226399426394 9991291251477142346 2643486680183132637 2644121823332896890 5051300244007253585 1538786222191600970 12728376270763391599 433290757473753408 6671076098476746844 1670517237677099538 10542293009261972318 12729245633305325379 8799912026276172494 11207442632727635288 11346491467796733236 1001026313546743341 16090317040302967587 4003776223415436261 16119043390089757096 14516801420192387078 17349432483216658810 1134771444064486255 2543861746777465314 10469109131518271580 12550522538376088993 6522598827251150596 3398580943429123548 7949003353662946439 1779515204305672306 13525305023114787237 1853718267863582580 17175986203770529184 2325599017833947281 9588766464566877681 3458840918026762550 5259060524700020205 3277754572772293382 9467527422649519385 6682977311389696971 18126802647351726698 4882178522207985276 12853634243737468120 14517971169020162549 14976585687761197920 895719440035572586 12362702272348874333 15957307399934031108 17684108850166636644 11794640073469408902 10291749968105698152 12862911004493068725 17229221418299415294 8297382210020113451 16785552231198040487 4442625791549589723 12958236222545303673 12906508061316401685 1489358970176339574 4421567805984611829 141300511464212494 4572269769326066035 9627540975016981045 6779160583378164762 9841401576218440020 5460900088800956128 4857070782299240511 6486575287215593483 4358132348863292510 10140240007346718338 11767740169156022716 7264380276789792273 2533577303102798234 13860904450368234627 13807386670946576516 12068311347552916128 14538877056874494571 13791300776678046410 6238377710533922421 3230124287944747345 312237977209435083 12800823553777715705 5747601740373794817 13431180698650425120 14454744114042462237 12143810746207677659 6768842486792797262 18035234107031440547 2808966549940161364 3288481536261321243 13192036400933731596 2330072706627738275 12842959506417631961 5596909680637011427 17826299163122125817 10983118251158454896 5818531451246729528 10819943024144432769 14436338605461849739 5710238331243984795 17270243186901512756 7936690131961106037 2790223667099527905 8428873971816734977 10511293951770812542 8772994274076727583 2327596792409634168 14742272831618955275 12610110232940745183 11323357106290618404 12029005863502140144 2537499925626818949 2023341186719635985 3077144687047391957 3732427291459646800 12742186646877644147 18157573983737831292 6053467807715903130 3455890474827476670 2510431008427113917 14457332339375519689 12154444869452414246 14213727630484628002 8722531862273781351 5429728113283754765 14157616986415440257 15254463830705026471 2704791982683289705 12545964272401637975 1986647255096295150 6776944276641020183 6648982091469939207 2201767146529982588 4191124738057522125 14443648895976569577 12655295915477562731 5593353965925794489 15638023038533906328 14725316761626417772 15089958683184708689 11413361749390596116 3320035623193566595 3975761906735672131 10738161690353507702 9463896211297401750 9034789666757063610 7456992089683471791 3711432221090127019 1459428070396622706 7830421677080357857 13951669807415345542 8951063102610183188 6080564606891984915 1700154946429030776 12892522287429662506 18250242912829441267 12176818742943988034 2439151749415248801 6233444444955424233 10203346277127113375 8713937367399225710 17013477244331974929 8854783651800726753 4668265630852975220 16074691220435437520 2107131049448991164 11446140160802025513 9501910990294837792 17227486263916798439 5328695365588062616 4575452568412726028 15132841856309461886 9529687910778036253 12889903350410655776 9304638720157600188 4512685155985589768 4599337223375541740 12507174062989762571 4309147089778694614 5991694233583798261 7366429074040652728 4187306994917543544 17843083482774216434 7999495942967504280 7166061572658126810 12014366395337655622 474798525927154361 17025185642205489585 12067522187288938867 2857405943471383100 1411016409591676701 7090513588338093181 9362334973367704762 13095521387861527861 3455017662820087150 1515313414283579081 8867056779492774189 14560319108020397701 8127160368258871147 2843306720755281735 14090346570100276885 12131413456507713205 4882428748742701604 9817716494107556538 2979979349547709958 285605627276988018 13210734229816965692 9136438844894118863 2786722366179890975 4868668308468274052 17432130795410230109 6359607879228217363 12420323568622317982 4534594418231681692 6366011981230766574 2197372585989741394 9792624801794267346 2239043455009719730 14904046568231014496 13525171770362322786 14050115791059130355 12230180758989367283 14063080225255012801 8210698379326741265 8242634350133905094 1467749217292743541 13568207591671643200 2616432740212601504 1062164307638190111 15534364094710994369 17828050761276088569 8927473360476530089 16200757816805044832 6580781402836897255 10937366356656961975 16959395590380864033 10855580741366123138 6501809554112082516 14338402057860587202 15917796569316165764 3068797922434675225 18363881423374870399 14607347859593524404 3265059506520913280 14287333519183458639 6927690506141225168 13117117284611142572 11840713137148926290 5971211820737779318 285712055604366947 5345634057571180260 2753752859033309247 11361579267761877790 14812436606723285542 13598118637084135073 1382626237201940545 286515755115031685 13889939538880401365 184079592826989871 5057683723022874123 6488560119344508614 6840451820466039692 2790784424657097485 1569128884260198123 14623646311363691750 8919594290289084568 6924502233529482409 274086350539085295 6419613870335332117 190475839054815071 2185153576517237701 2661553353767539225 16461818106190580344 8079258206072134290 13584298717357036303 9824105934971551808 16622555976763633834 12777152704839681802 294
next_genome_id: 10100
next_species_id: 142
threshold: 6
innovations:
  next_node: 18
  next_innovation: 38
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 11, 24], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 12, 26], [1, 14, 30], [1, 16, 34], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 13, 28], [2, 15, 32], [2, 17, 36], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 9, 20], [3, 10, 22], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [9, 7, 21], [10, 6, 23], [11, 6, 25], [12, 7, 27], [13, 7, 29], [14, 5, 31], [15, 5, 33], [16, 8, 35], [17, 8, 37]]
  splits: [[0, 6, 11], [1, 5, 14], [1, 7, 12], [1, 8, 16], [2, 5, 15], [2, 7, 13], [2, 8, 17], [3, 6, 10], [3, 7, 9]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11394142681456926, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.497478026051648, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7902474225934384, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.9454290217370014, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6249941545832629, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.52133940488826, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.21734390533709458, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.43211104285844415, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4919917471427377, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2895656911193307, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.004349715955988209, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5729353039672538, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8447163938051752, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0362106353913147, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6200807006773107, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8078021038659465, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3429484697841019, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.29834326862811134, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8795941434047589, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5008930169826122, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.08589337553034268, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.497478026051648, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7902474225934384, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1245101712779917, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5779534764158185, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0606513917781837, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5376358232766367, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2978446801570436, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15170155711609778, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5288227141600099, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.08385379339011538, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5729353039672538, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8447163938051752, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0362106353913147, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6226218411482489, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7621638386771754, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3429484697841019, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6626366221249856, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2429922450908113, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.7346453838636577, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11394142681456926, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.497478026051648, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7902474225934384, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.9454290217370014, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6249941545832629, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.52133940488826, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.21734390533709458, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44999371544298483, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.25792064245848006, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6616066474815665, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6757064387423924, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4780814118997567, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8447163938051752, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0362106353913147, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2803904714430447, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8078021038659465, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3429484697841019, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.29834326862811134, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3580906476739414, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.242622040158154, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7650058100490182, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.497478026051648, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7902474225934384, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.8228616841692333, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.266849055818284, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0606513917781837, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.099540030802232, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19132265226720274, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5627920182068208, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.12457114294249094, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.11501833145146927, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5729353039672538, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0830172584968931, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5250467906802214, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.993881619419702, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3612218807367817, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3429484697841019, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2415734591664749, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2492308912544487, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.173369637056723, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11394142681456926, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.497478026051648, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.66424454475175, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.9454290217370014, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6249941545832629, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.52133940488826, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.34151074783287055, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.43211104285844415, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2827038999544726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2895656911193307, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.004349715955988209, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0918387214698806, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8447163938051752, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0362106353913147, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0966814444092692, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8078021038659465, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3429484697841019, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07078439127303662, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8795941434047589, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5008930169826122, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7650058100490182, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.533951154051819, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7902474225934384, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.8228616841692333, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.266849055818284, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0606513917781837, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.099540030802232, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6053494660275864, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4919917471427377, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6369304749575025, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.08385379339011538, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5729353039672538, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8447163938051752, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5250467906802214, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6200807006773107, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3612218807367817, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3429484697841019, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.489357579507137, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2492308912544487, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.173369637056723, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2429674427385163, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4590982131374415, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7902474225934384, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.6450599148265463, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.49921197138028645, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0606513917781837, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5376358232766367, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1589751654419398, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.48379503442281235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.03436553572460144, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.035641796039522916, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9516822414700816, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8447163938051752, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0362106353913147, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.25187635313321, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7621638386771754, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3429484697841019, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6626366221249856, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6359975680576326, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.7346453838636577, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.08589337553034268, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.497478026051648, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7902474225934384, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.8228616841692333, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5392366045313196, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1557316654423195, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.099540030802232, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19132265226720274, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4919917471427377, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6369304749575025, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.08385379339011538, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5729353039672538, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8447163938051752, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5250467906802214, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6226218411482489, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3612218807367817, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3429484697841019, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.164792218609369, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6853391346332072, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.7346453838636577, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.08589337553034268, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.497478026051648, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7902474225934384, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.8228616841692333, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.266849055818284, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0606513917781837, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.099540030802232, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19132265226720274, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.48379503442281235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1360010473350797, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.08385379339011538, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5729353039672538, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.007009267401861, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6703561472631012, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6226218411482489, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7621638386771754, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3429484697841019, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6626366221249856, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4492457927314064, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.173369637056723, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7650058100490182, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3111554800503509, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7902474225934384, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.497638838032322, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6249941545832629, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.52133940488826, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.099540030802232, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.047601994802263264, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1291761224503158, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2895656911193307, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.08385379339011538, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5729353039672538, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4479672583872623, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5250467906802214, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9789184213322748, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3612218807367817, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3429484697841019, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.29834326862811134, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.051539432277254, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.124398570760296, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.20080123851129986, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.497478026051648, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7902474225934384, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.8228616841692333, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.49921197138028645, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0606513917781837, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.14359735321704947, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2978446801570436, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11269941866107236, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5288227141600099, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07412364038654225, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6064893044780721, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8447163938051752, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0362106353913147, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6226218411482489, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3061428302699816, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6475532155833346, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6626366221249856, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6853391346332072, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.7346453838636577, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11394142681456926, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.497478026051648, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7902474225934384, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.8228616841692333, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.49921197138028645, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1716362248082104, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5376358232766367, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2978446801570436, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.26415317114691983, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2895656911193307, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.08385379339011538, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9911694987369588, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8447163938051752, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0362106353913147, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6200807006773107, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8078021038659465, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3429484697841019, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5386105092940849, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8795941434047589, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.7346453838636577, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11394142681456926, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4973344924377294, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7902474225934384, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.4708018450443925, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.565783168973252, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.52133940488826, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.21734390533709458, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.43211104285844415, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4713155987145248, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2895656911193307, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.004349715955988209, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1576419726442249, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8447163938051752, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.521548627978325, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6200807006773107, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6456814921177199, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3429484697841019, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0342141133923592, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8795941434047589, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5008930169826122, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7829036599860055, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.864936267563644, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.5435645960827897, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5304405800653789, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.15345775239045428, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5313457067836214, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4105259885900847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3022045845262514, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5342747284893368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.420183539145495, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6063520281273407, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6915010596638357, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1891934856235945, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1057290708300629, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6817623468175142, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.598443404600381, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.17743691975060705, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8559126923965993, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.582032003193905, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3510871266719935, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7829036599860055, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.864936267563644, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.5435645960827897, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.829629154082403, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.15345775239045428, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5313457067836214, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4105259885900847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3022045845262514, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3471613327475997, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.420183539145495, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6063520281273407, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6979068905969734, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5148113994987735, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1057290708300629, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.452404375190081, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.598443404600381, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.06833041501266418, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4607371583060837, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1254549011148977, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3510871266719935, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9956879974133694, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.019866657453789, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.6027048696803075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.136020805579477, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3958210039744191, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.0505562969088005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4105259885900847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3022045845262514, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5342747284893368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3584432217952053, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4484181520906597, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8929245743788028, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1891934856235945, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2852717723419183, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.1318271190490394, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3297706345860869, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.593983911812419, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4912801009395031, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0099533558116065, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2503751289047743, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.795004463087344, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.218055147584156, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.475120489609564, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5304405800653789, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.15345775239045428, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7035381181943614, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.324530538907488, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48136737998986046, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5342747284893368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3337965528507672, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4065049204353413, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.804580911847381, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1891934856235945, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1057290708300629, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6817623468175142, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.598443404600381, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1499680437375625, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4912801009395031, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.582032003193905, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3510871266719935, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5820758586696007, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.938287966889265, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.5435645960827897, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5304405800653789, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.15345775239045428, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8551186134024578, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4105259885900847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7973548225254181, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7770177380138474, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.49598306940161585, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4484181520906597, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.804580911847381, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.012204220505059, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.575651744792514, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6817623468175142, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.15887719310667087, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.033951082998887105, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4912801009395031, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.582032003193905, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3510871266719935, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.420269812094548, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.292007925779659, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.6027048696803075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.136020805579477, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3958210039744191, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.672191772116806, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1450239041131542, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3022045845262514, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5342747284893368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3584432217952053, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4484181520906597, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.30030142877899685, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.661249164906232, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.690298828342932, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.1318271190490394, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.598443404600381, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1499680437375625, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.20276396905625416, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3716225293699227, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6175907628721162, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.795004463087344, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.643513599589435, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.514470056377795, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5304405800653789, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.15345775239045428, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6402637817751655, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4105259885900847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3022045845262514, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5342747284893368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.420183539145495, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8145043612024567, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6979068905969734, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.09649541787958846, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8119651313398758, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.624244511299323, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.598443404600381, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1499680437375625, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1310641419610687, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2391738357412997, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3510871266719935, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9956879974133694, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9822067568834525, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.293946260827254, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.4075562240830575, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3958210039744191, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.672191772116806, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4105259885900847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4369918075410008, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5342747284893368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3584432217952053, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4484181520906597, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.30030142877899685, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44031056200403484, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2852717723419183, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6817623468175142, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.598443404600381, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4094304754991859, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4912801009395031, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8020031470596757, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8908774910780431, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.403640932105603, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.019866657453789, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.475120489609564, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5304405800653789, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.15345775239045428, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7035381181943614, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4105259885900847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3022045845262514, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5342747284893368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5247501042324576, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4484181520906597, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7106957294486596, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1891934856235945, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9934031640524358, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6817623468175142, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.598443404600381, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.033951082998887105, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9478355065072304, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5233419256153083, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3510871266719935, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7829036599860055, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.019866657453789, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.5435645960827897, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8564708549402853, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3958210039744191, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5422572427714694, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4105259885900847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3022045845262514, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5342747284893368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3584432217952053, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6063520281273407, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4662155930211749, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1891934856235945, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5440177561737254, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6817623468175142, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.598443404600381, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1499680437375625, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4912801009395031, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3716225293699227, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3510871266719935, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3404971665818976, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3933681147267603, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 6.292388497904782, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14523992778056763, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.167314501816955, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8450658149996448, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8519369929223832, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.911799268373815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2113896956946661, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3350158651447186, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7489756897766222, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.007225765764850234, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4645351565645983, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.41122917048335617, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2676963553399496, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3904627966395918, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9235013521802955, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.49059914678041905, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0370065815975145, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0288121140933697, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7926548032829281, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3933681147267603, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.793584162846148, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14523992778056763, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.167314501816955, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8450658149996448, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9614700637463471, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.911799268373815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5255747558522461, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6924039362798883, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7489756897766222, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.007225765764850234, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4645351565645983, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.41122917048335617, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.077615959259515, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.19062203358052615, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9235013521802955, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6907456495620918, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0370065815975145, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0288121140933697, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3404971665818976, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3933681147267603, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.1924641896124335, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14523992778056763, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.167314501816955, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4744053585549717, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8519369929223832, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7818291752959665, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.601641375050455, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3350158651447186, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7489756897766222, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.007225765764850234, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2826749268307627, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2869316960214916, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2676963553399496, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.38231478982112344, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6836847896491594, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.49059914678041905, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0266568465310288, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0288121140933697, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3404971665818976, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3933681147267603, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 6.644946010006067, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7409148084531658, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.998609014166981, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8450658149996448, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4603968643895417, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7693622738713852, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2113896956946661, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3467836536346227, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7489756897766222, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.36586420833618694, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6340316875870287, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.42478415325185714, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9275093589946655, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.38231478982112344, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9235013521802955, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0581778168913645, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0266568465310288, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0288121140933697, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3404971665818976, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3933681147267603, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.474273293582625, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14523992778056763, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.998609014166981, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8450658149996448, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5861615370654545, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6368528029396385, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.601641375050455, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5691619903298886, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9020907763712972, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.163234631856603, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9791235225726569, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4724725642824672, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5247725422733431, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.38231478982112344, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0006249477843654, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.381415523548624, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6882924810427136, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0288121140933697, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3404971665818976, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3933681147267603, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 6.292388497904782, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.412989331790955, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.167314501816955, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6820582066702012, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8519369929223832, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.911799268373815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2113896956946661, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3350158651447186, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7489756897766222, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.007225765764850234, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4645351565645983, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4955932192308543, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2676963553399496, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3904627966395918, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9235013521802955, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7276325607557022, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0370065815975145, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0288121140933697, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3404971665818976, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3933681147267603, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.474273293582625, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5968950110420996, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.998609014166981, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3625216118479808, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9216311112951148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0594909977202422, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3846250291957798, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.07532916835905279, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.187003438565227, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.004251852665626332, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6340316875870287, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.372760165550214, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.077540559824528, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.273653469965379, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.211297405223955, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.49059914678041905, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0266568465310288, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0538960601357212, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3404971665818976, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0492876461999177, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 6.292388497904782, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14523992778056763, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.167314501816955, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8450658149996448, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.058720519189979, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8322369819458943, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8822230790100227, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3350158651447186, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7489756897766222, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.007225765764850234, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.13956317125798956, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.41122917048335617, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2676963553399496, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3904627966395918, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6836847896491594, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.49059914678041905, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0370065815975145, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0288121140933697, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3404971665818976, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3933681147267603, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 6.292388497904782, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.20590392719030542, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.167314501816955, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4744053585549717, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8519369929223832, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.911799268373815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9996953739311216, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3350158651447186, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7489756897766222, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.007225765764850234, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.581200923510798, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.41122917048335617, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2676963553399496, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.27823072790138514, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6836847896491594, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.48779782205836814, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0370065815975145, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.168168675458359, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3404971665818976, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.276483003030508, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 6.710475750967231, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14523992778056763, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.167314501816955, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4744053585549717, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4303389634671628, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.911799268373815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7505375759089299, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5691619903298886, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1719557044157676, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.007225765764850234, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4645351565645983, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4305985192331344, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6272044857609262, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.38231478982112344, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9908594989203403, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.49059914678041905, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0266568465310288, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0810187821037092, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3358798005662879, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3933681147267603, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 6.266093367788406, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14523992778056763, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.998609014166981, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8450658149996448, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4303389634671628, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.911799268373815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1714979261377732, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5691619903298886, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9020907763712972, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5867360139614304, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4017112100653029, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.06527540001718829, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.212315909477458, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.38231478982112344, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0006249477843654, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.49059914678041905, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0266568465310288, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0288121140933697, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8247781572190679, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.347416758249149, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2947442607250976, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1466693351893131, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0791968686094164, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6996658996124216, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5808797186536785, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0578810463771484, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7987843007709503, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.02863722196522, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.9773795202288795, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3876222250678011, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.34167981058474434, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.46487276395918153, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.788898470976672, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7248604823592311, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6221980868691881, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6491132366535362, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.18204342018055875, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4761326856703256, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8247781572190679, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.920243706332691, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7412230018109232, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1466693351893131, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0791968686094164, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8563685653751664, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5808797186536785, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0578810463771484, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7987843007709503, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.032251578811393844, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.9773795202288795, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7652628164513152, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.34167981058474434, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.46487276395918153, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.788898470976672, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5857393288143771, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6221980868691881, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6491132366535362, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.18204342018055875, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.430255411979412, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9449287955874375, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.347416758249149, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8733585583721843, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1466693351893131, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0791968686094164, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6996658996124216, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4827237491361105, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.776406844581785, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5943634086710532, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1886348223332053, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.908210322127851, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3876222250678011, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.34167981058474434, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.20975430477503199, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.788898470976672, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.42638090073952273, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6221980868691881, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2277632353301713, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.31528982670783123, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4761326856703256, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8247781572190679, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.347416758249149, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2947442607250976, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1466693351893131, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0791968686094164, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6996658996124216, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5808797186536785, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.030957277596915, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.644103235856129, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.02863722196522, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.1531432805656996, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3876222250678011, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.435055365057617, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.46487276395918153, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.788898470976672, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7248604823592311, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16345203420003673, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6491132366535362, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.44106265755863805, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4761326856703256, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8247781572190679, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.981821024236507, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2947442607250976, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6122418017089348, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0791968686094164, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6996658996124216, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5808797186536785, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0578810463771484, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2166565806766891, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.02863722196522, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.9773795202288795, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3876222250678011, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.34167981058474434, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.46487276395918153, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.2070824280793024, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7248604823592311, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7279028732418487, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6491132366535362, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.18204342018055875, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4761326856703256, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8247781572190679, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.951498704789787, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3865896021013495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1466693351893131, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0791968686094164, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6996658996124216, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5808797186536785, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.350797045423197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0395453785734063, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.02863722196522, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.3667296368024395, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3876222250678011, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2375135102418024, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4439850091216129, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.788898470976672, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4353711277123089, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6221980868691881, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6491132366535362, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.18204342018055875, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4761326856703256, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8247781572190679, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.347416758249149, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.543253626503756, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.869800258797466, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0791968686094164, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6996658996124216, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5808797186536785, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0261576348297083, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5059889127960548, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9681495089826385, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.9773795202288795, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5005558787981462, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2955130073605814, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8182324286524645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1814181555616425, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7248604823592311, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6221980868691881, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6491132366535362, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5451902359840941, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.17611602538800364, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5057767070903372, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.347416758249149, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3591816806520227, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1466693351893131, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.5452488774173103, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0662198953458573, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5640961099517798, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0578810463771484, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7987843007709503, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4765563709871072, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.9773795202288795, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3876222250678011, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.34167981058474434, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.1465142947043352, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.788898470976672, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7248604823592311, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6221980868691881, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6491132366535362, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.18204342018055875, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4761326856703256, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9502018162931808, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.448378653434073, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07587565925031325, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0017995964711846, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7274681214867154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9830797153415848, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3785184143766132, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7938042970229091, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.259397023126542, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8297836344116462, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.27783911500597436, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8187241154603866, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.21716281336499393, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1968925028738213, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6055049370760786, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.869670035726501, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8521898417112304, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.12624863756100912, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9533783012137167, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.226018986551325, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9502018162931808, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.94732338035312, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07587565925031325, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0017995964711846, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1946646305185902, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9830797153415848, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3785184143766132, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7938042970229091, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7867746155983975, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1335894329069616, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.27783911500597436, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.812999676325954, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.21716281336499393, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1968925028738213, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6055049370760786, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.869670035726501, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.15071083188682421, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.12624863756100912, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4956456255407359, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.226018986551325, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8693307277381614, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.448378653434073, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07587565925031325, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.1532218527252818, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.17317093683183354, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9830797153415848, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3785184143766132, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7938042970229091, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5434136984716409, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8297836344116462, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.21370217807939915, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8187241154603866, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.10916904553494024, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5674039708584244, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.309614667673507, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.1862014817597113, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8521898417112304, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.12624863756100912, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9400302443571641, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5618029765383612, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8693307277381614, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.448378653434073, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07587565925031325, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.208587646970903, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09865531655512694, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9830797153415848, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3785184143766132, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6724578383375128, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.259397023126542, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8297836344116462, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.23747773911332057, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8187241154603866, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.29068787316155675, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5674039708584244, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.309614667673507, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.1862014817597113, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7648182116630287, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.12624863756100912, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.47163085585186737, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5618029765383612, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8693307277381614, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.274773927663042, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.05735755885141569, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.372760101249764, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.13603200423217268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9830797153415848, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3785184143766132, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7938042970229091, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5763102199444157, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.569848033265169, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.21370217807939915, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8187241154603866, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.12356807559966436, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5674039708584244, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.309614667673507, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.1862014817597113, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8521898417112304, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.12624863756100912, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9533783012137167, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5618029765383612, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.189698916280236, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7071373127221965, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.380541899722415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4737983575335113, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.38969134548189144, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7553829330985058, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9673638071740234, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.23648622395401733, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20970246817687688, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5238414272697125, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5614637665150553, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7378259788404776, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6259148871111582, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8111257289016751, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.9079337641006764, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1975701437539714, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5962902537221392, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9812167404160075, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.47686134568193717, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.14851230173725655, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.189698916280236, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7071373127221965, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.366713824149317, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4737983575335113, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8033306359026158, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7553829330985058, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9673638071740234, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4736370556929703, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6216713805645844, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5238414272697125, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8637754911782685, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4823881163243278, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6259148871111582, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8111257289016751, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.9079337641006764, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6300191892803304, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5962902537221392, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6269856109822025, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.47686134568193717, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.14851230173725655, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4267878244600594, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7071373127221965, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.380541899722415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4737983575335113, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.38969134548189144, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.468627614360949, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9125358616380914, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0318430722942384, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20970246817687688, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6253225373071416, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5614637665150553, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9832275766732042, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6259148871111582, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4839630595505275, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.9079337641006764, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.16130208215432495, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5962902537221392, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9812167404160075, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.916647936895442, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.17048570863356682, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.189698916280236, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7071373127221965, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.533179528877581, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4737983575335113, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.38969134548189144, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7553829330985058, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9255205222415492, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.23648622395401733, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20970246817687688, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5238414272697125, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19854483097986403, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7378259788404776, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6259148871111582, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8111257289016751, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.9079337641006764, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1975701437539714, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7858882375431193, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9812167404160075, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.659316032977272, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.14851230173725655, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.189698916280236, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7071373127221965, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.380541899722415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4737983575335113, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.38969134548189144, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7553829330985058, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.43284805257369496, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.23648622395401733, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20970246817687688, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6253225373071416, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5614637665150553, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9832275766732042, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2884448322127509, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4742799973019098, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.9079337641006764, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9406084722594312, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5962902537221392, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6377211667512923, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.33941708269780746, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1313873055961, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.189698916280236, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7071373127221965, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.616995753399925, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7120095941957899, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.43546609098689265, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7553829330985058, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9673638071740234, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.23648622395401733, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20970246817687688, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6253225373071416, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5614637665150553, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9832275766732042, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2884448322127509, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8111257289016751, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.013939924379843927, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1975701437539714, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5962902537221392, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.0288813922893714, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.33941708269780746, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.23733657335997793, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.189698916280236, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2216335169053645, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.407344857215381, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4737983575335113, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.38969134548189144, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7553829330985058, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9673638071740234, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.23648622395401733, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20970246817687688, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6253225373071416, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5614637665150553, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9832275766732042, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2884448322127509, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8399033377272298, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.9079337641006764, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.16130208215432495, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5962902537221392, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9812167404160075, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.33941708269780746, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.17048570863356682, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.189698916280236, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7071373127221965, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.9271625066714515, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14636511812965114, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.10796056183868386, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10996312276353537, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9673638071740234, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.23648622395401733, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20970246817687688, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6108979610297293, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5614637665150553, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9832275766732042, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6259148871111582, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8399033377272298, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.9079337641006764, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.774676829071208, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5962902537221392, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0167338359951374, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.47686134568193717, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.14851230173725655, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.189698916280236, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7071373127221965, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.380541899722415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4737983575335113, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3692786959451856, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7553829330985058, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.058589689770987, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.23648622395401733, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20970246817687688, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5238414272697125, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5614637665150553, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7378259788404776, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6259148871111582, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8111257289016751, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.347354910505214, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.556360360026154, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5962902537221392, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9812167404160075, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.47686134568193717, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.14851230173725655, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.189698916280236, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7071373127221965, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.870230667644701, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4737983575335113, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.38969134548189144, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7553829330985058, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9673638071740234, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.23648622395401733, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20970246817687688, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6253225373071416, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5614637665150553, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9832275766732042, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6259148871111582, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.702054660582141, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.9079337641006764, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1975701437539714, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.004011310600185447, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9812167404160075, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.33941708269780746, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.17048570863356682, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.43587864916857205, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.598092214358918, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.079381417262337, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2228551611849237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0981551323333636, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08334241195064557, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.216040836590227, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.117366894852052, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5140978138348844, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.552326989359726, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.03094577499876, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4010958840550236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28824280902097893, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6889845202011136, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.773759222234685, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2631369681978204, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.139520856264539, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.41673278795496904, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8563971204519834, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.246523642678738, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6949174390864667, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.598092214358918, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.079381417262337, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9411290770200313, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.5124779911500355, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07373531661020949, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.216040836590227, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.117366894852052, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5140978138348844, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.552326989359726, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.03094577499876, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.3392848464184004, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28824280902097893, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6889845202011136, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.773759222234685, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2631369681978204, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.139520856264539, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.40646727513286357, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8563971204519834, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.246523642678738, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0036940374333369608, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.064137249699342, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.079381417262337, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8934643654603107, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0981551323333636, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08334241195064557, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.077162107168768, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7999062549454934, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5140978138348844, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.552326989359726, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.03094577499876, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3711096244529672, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7462387116667943, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1274846444278657, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.25159159368794626, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2631369681978204, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7086247099914174, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7729980630096644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7867177914101433, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5280102087095473, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2616002035980508, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.598092214358918, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.079381417262337, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2228551611849237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8023624011575123, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08334241195064557, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.216040836590227, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.117366894852052, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5140978138348844, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1084436576026553, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.03094577499876, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4010958840550236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6144955559982568, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6889845202011136, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.871886990276347, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.05084181884976, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.139520856264539, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3148133044423652, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8563971204519834, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.246523642678738, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.05444036963914689, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.598092214358918, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.079381417262337, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2228551611849237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0981551323333636, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08334241195064557, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.216040836590227, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.117366894852052, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5140978138348844, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9369275625392217, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.03094577499876, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.9116869079344663, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28824280902097893, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6889845202011136, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.47976332488046, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2631369681978204, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.139520856264539, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.41673278795496904, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8563971204519834, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9048856199270849, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0036940374333369608, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.064137249699342, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.079381417262337, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8934643654603107, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0981551323333636, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08334241195064557, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.077162107168768, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.117366894852052, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.697045301026864, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3129631495913583, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.597927825944314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4010958840550236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7462387116667943, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6500916068520528, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.25159159368794626, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2631369681978204, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.08726120825903216, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4530000646002185, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8563971204519834, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.763594284552787, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2280135432610797, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.9524390229929725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.293946260827254, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4809448208686042, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5000286782722296, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5960015646226253, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4105259885900847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8620178903935866, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7300654448307027, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6047919917278037, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5606053482890168, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.320589803813157, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.690450070076617, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.019271383787635, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.0849558095874827, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9162260586193857, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8454339570784104, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4467916389468951, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.362209785305742, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.05783810460784389, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5493281428397057, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.5913491331083955, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.041232320694344, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4809448208686042, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5000286782722296, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5960015646226253, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6110194502234285, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8620178903935866, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.36246725956863246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17142241911369074, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19865510980350995, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.320589803813157, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37429971520234195, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.57989761251954, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.0849558095874827, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9162260586193857, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.21523455376453188, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4467916389468951, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.362209785305742, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.05783810460784389, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5493281428397057, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.680210571251322, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.293946260827254, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4809448208686042, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5000286782722296, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5960015646226253, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4105259885900847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8620178903935866, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4197515642968811, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6842508636408876, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19865510980350995, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5344858801302337, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37429971520234195, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.019271383787635, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3261879526415534, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9162260586193857, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.21523455376453188, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4722230411333531, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.362209785305742, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.05783810460784389, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3143983823197254, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.680210571251322, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.293946260827254, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.286012431290536, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4245480632342248, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3351761550464383, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4105259885900847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8620178903935866, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.36246725956863246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.420183539145495, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19865510980350995, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.320589803813157, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1290291161823076, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.4410565653917455, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.0849558095874827, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32157317801511953, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.21523455376453188, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4467916389468951, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.362209785305742, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.05783810460784389, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5493281428397057, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.680210571251322, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.293946260827254, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4809448208686042, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.817378631336375, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5960015646226253, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4105259885900847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3139890914340434, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.36246725956863246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.420183539145495, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19865510980350995, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.320589803813157, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37429971520234195, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.019271383787635, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9245267183606503, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9162260586193857, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5924472922938491, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4467916389468951, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.362209785305742, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4096413310973601, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.34780072781522775, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.218005022173097, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.899803918662658, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4809448208686042, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.010444140101171562, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5960015646226253, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4105259885900847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8620178903935866, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.36246725956863246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.420183539145495, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19865510980350995, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.320589803813157, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6026236464579646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.019271383787635, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.0849558095874827, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7848995615315901, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6440342746951717, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9793754941313165, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7611524449437748, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.29614407348327443, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5493281428397057, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.680210571251322, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.293946260827254, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4809448208686042, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08121158700572773, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7007564639766106, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4105259885900847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8620178903935866, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.36246725956863246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.420183539145495, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19865510980350995, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.320589803813157, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37429971520234195, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.019271383787635, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.0849558095874827, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9162260586193857, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3854393135883101, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2092878564313374, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0986195388485043, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.010071993166627921, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5493281428397057, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.680210571251322, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.732974851776234, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7010761221051591, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5000286782722296, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8273262509175825, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4105259885900847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8620178903935866, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.36246725956863246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.420183539145495, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19865510980350995, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5057067155892623, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37429971520234195, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.019271383787635, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.0849558095874827, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7920502244290755, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.21523455376453188, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4467916389468951, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.362209785305742, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.46426227788689495, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5493281428397057, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.680210571251322, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.293946260827254, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4809448208686042, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.23142708401369116, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5960015646226253, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4105259885900847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8620178903935866, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.49486597840583557, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5015256339941466, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5052118188814411, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.320589803813157, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37429971520234195, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0294415623139552, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4680158765444224, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2320148398360178, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.04198271041230087, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4467916389468951, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.13654238255641069, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.05783810460784389, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5493281428397057, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.680210571251322, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.293946260827254, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4809448208686042, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5000286782722296, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5960015646226253, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1358929040036192, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8620178903935866, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.36246725956863246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2351121261979483, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.08368836732920906, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.320589803813157, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37429971520234195, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.019271383787635, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.0605404217900447, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9162260586193857, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6817533065559149, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4467916389468951, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.362209785305742, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.05783810460784389, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3404971665818976, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2955388600703603, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2861895648307964, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.591110402426225, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.167314501816955, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8450658149996448, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.8494800848982154, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.014376621244503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2113896956946661, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.681402417692619, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7489756897766222, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5970530393828807, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4357873208751204, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.41122917048335617, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1463227980853008, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5272166725562353, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.73924045832415, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8853709133832401, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0041153861877623, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8650459548415803, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3404971665818976, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7393577001627796, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.04928303829243891, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9440096082623189, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.167314501816955, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8450658149996448, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.665187998391336, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3540631122856763, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2113896956946661, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.13245001764235564, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4849414332491201, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0831693156423097, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4987815406076046, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.41122917048335617, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1463227980853008, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.6821653071625444, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9235013521802955, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8344256255110541, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0041153861877623, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1635413986984096, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.697505336006933, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38611144810117026, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.727652551313448, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5706788324838095, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9299460896558356, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.51881407505361, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5687419775369806, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0999367066306673, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8529978052546796, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.866070446033193, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.4152209078854208, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.232494161066243, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7462387116667943, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8879372679398022, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.17591202657224686, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9829844618117864, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.04919805237384445, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46609907287749913, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2858708069486842, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.565112634290671, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.697505336006933, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38611144810117026, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.079381417262337, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5706788324838095, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9299460896558356, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06950935305618844, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8473892352860721, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.117366894852052, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3460449718696412, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.866070446033193, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.4152209078854208, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0288288999784683, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7462387116667943, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8879372679398022, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.17591202657224686, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9829844618117864, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.04919805237384445, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46609907287749913, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2858708069486842, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.565112634290671, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.697505336006933, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38611144810117026, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.079381417262337, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5706788324838095, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5112250518495212, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.51881407505361, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8473892352860721, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0074802605474338, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9456923417788594, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.866070446033193, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.4152209078854208, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.232494161066243, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7462387116667943, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8879372679398022, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.17591202657224686, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9829844618117864, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.04919805237384445, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46609907287749913, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2858708069486842, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.565112634290671, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.697505336006933, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0991357574035803, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.905592433544311, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5706788324838095, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9299460896558356, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6437077954562532, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8473892352860721, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.117366894852052, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6886102976183213, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.866070446033193, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.4152209078854208, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8739472579061287, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7462387116667943, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8879372679398022, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.17591202657224686, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9829844618117864, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.04919805237384445, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46609907287749913, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2858708069486842, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5008497997983103, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.697505336006933, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38611144810117026, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.079381417262337, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5706788324838095, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9299460896558356, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.51881407505361, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8473892352860721, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.117366894852052, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9456923417788594, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6839755054931733, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.8481138263008465, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.232494161066243, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9672498069131443, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8879372679398022, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3621455721380474, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.916143618317629, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.06560691645107569, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5285312033413332, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2858708069486842, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.565112634290671, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.697505336006933, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38611144810117026, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.026532119413808, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6854417552620724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9299460896558356, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.51881407505361, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8473892352860721, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.117366894852052, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.877361354585567, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5034486927216661, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.203406227743554, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.232494161066243, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7462387116667943, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8879372679398022, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.17591202657224686, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9829844618117864, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.04919805237384445, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.40201700462480117, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2858708069486842, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.565112634290671, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.697505336006933, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6139401498588875, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.079381417262337, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.274230225325498, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9507413475525046, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8408483897747245, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8473892352860721, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.117366894852052, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.561322262182967, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.866070446033193, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.4152209078854208, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1305974382753747, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7462387116667943, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8879372679398022, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.741187776976332, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9829844618117864, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.37072015501446065, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46609907287749913, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2858708069486842, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.565112634290671, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20655582456025645, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.48452700093649503, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.079381417262337, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5706788324838095, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.331176906164445, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.51881407505361, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8473892352860721, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6367808673404715, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9456923417788594, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.866070446033193, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.4152209078854208, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8891222992671619, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7462387116667943, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8879372679398022, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.17591202657224686, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9829844618117864, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.04919805237384445, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.169617127279737, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2858708069486842, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.565112634290671, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2064722308969582, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38611144810117026, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.079381417262337, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1632959302784505, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9299460896558356, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.51881407505361, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5598285031280616, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.117366894852052, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9456923417788594, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.375240471564749, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.4152209078854208, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.232494161066243, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7462387116667943, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8879372679398022, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.17591202657224686, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9829844618117864, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.04919805237384445, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46609907287749913, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2858708069486842, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.565112634290671, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.697505336006933, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.14535143758213825, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.576477145956769, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5706788324838095, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9299460896558356, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.51881407505361, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.685958777954186, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.117366894852052, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9456923417788594, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6528803669762537, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.4152209078854208, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.46385283988798387, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7462387116667943, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8879372679398022, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.17591202657224686, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9829844618117864, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.25149894797684175, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46609907287749913, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.48461381236526935, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.605693799917734, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.697505336006933, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38611144810117026, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.2474988192221645, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5706788324838095, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9299460896558356, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2251288327321589, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8473892352860721, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.117366894852052, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9456923417788594, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.866070446033193, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.4152209078854208, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.232494161066243, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7462387116667943, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.1784842843390123, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.014609815820527783, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9829844618117864, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5021377162818921, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46609907287749913, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.688566523179606, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.17711996693153953, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.697505336006933, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5679892333749303, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.079381417262337, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7708069731574398, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1450371552513503, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4154497012542337, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.067005732180325, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.117366894852052, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.297362021065468, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.866070446033193, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.4152209078854208, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.232494161066243, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6676705824055262, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9244849692669836, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.17591202657224686, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9829844618117864, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.04919805237384445, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5931128471990825, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2858708069486842, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.565112634290671, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.697505336006933, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38611144810117026, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.097684255268385, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5706788324838095, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9299460896558356, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.51881407505361, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8473892352860721, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.117366894852052, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9456923417788594, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.866070446033193, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.4152209078854208, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.232494161066243, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7462387116667943, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6389160133186218, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.17779093891600303, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2804462105321877, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.04919805237384445, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3106135564789352, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4652726996695207, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.565112634290671, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.697505336006933, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38611144810117026, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.490451326643052, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5706788324838095, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9299460896558356, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.51881407505361, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6932280357535594, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.117366894852052, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9456923417788594, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.866070446033193, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.575885920097468, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6634261363000382, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7462387116667943, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8879372679398022, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.17591202657224686, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9829844618117864, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.04919805237384445, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46609907287749913, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2858708069486842, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.565112634290671, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.697505336006933, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38611144810117026, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.079381417262337, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5706788324838095, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9299460896558356, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.51881407505361, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8473892352860721, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9938485014345535, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9456923417788594, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.866070446033193, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -4.521075077794702, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.339462335553085, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2771374070958021, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8879372679398022, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.17591202657224686, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.03167390440597, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.04919805237384445, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46609907287749913, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9875606934055781, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.862314398202695, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.697505336006933, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15827278848796308, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.079381417262337, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5706788324838095, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9299460896558356, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.51881407505361, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8473892352860721, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.117366894852052, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2251182484745446, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.073465372544384, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.696856431123118, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.232494161066243, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.5415778189697162, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8879372679398022, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4929468252933012, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9829844618117864, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.04919805237384445, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46609907287749913, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2858708069486842, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.565112634290671, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.697505336006933, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7830831224395036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.079381417262337, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2812613001453326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2298313810291095, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.40830391959492546, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8473892352860721, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.117366894852052, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4220225787218641, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.866070446033193, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.08458109737311115, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.232494161066243, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7462387116667943, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0074884133244066, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.17591202657224686, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9829844618117864, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.04919805237384445, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46609907287749913, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2858708069486842, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.565112634290671, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.697505336006933, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38611144810117026, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.079381417262337, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5706788324838095, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9299460896558356, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.51881407505361, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8473892352860721, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.117366894852052, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9456923417788594, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.866070446033193, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.4152209078854208, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8561068349381535, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7462387116667943, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8358081404981104, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4080058171301679, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9829844618117864, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.04919805237384445, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46609907287749913, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2858708069486842, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.565112634290671, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0637910284081074, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.22622487088065033, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.079381417262337, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5706788324838095, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9299460896558356, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5260095629432384, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.599289108803267, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3960815144597827, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9456923417788594, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8095885817239822, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.4152209078854208, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.232494161066243, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7462387116667943, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4014775852953088, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.17591202657224686, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9829844618117864, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7242064525250058, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46609907287749913, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2858708069486842, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.565112634290671, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8263183375008962, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7607100116875616, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.6733755875252205, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5706788324838095, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9299460896558356, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.51881407505361, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.3112366827506348, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7418559230611073, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9456923417788594, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.866070446033193, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.4152209078854208, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.232494161066243, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5393782260807176, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7847846815015789, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.17591202657224686, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9829844618117864, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.04919805237384445, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.831399794918612, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9794089594889879, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.565112634290671, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.697505336006933, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3760701623469393, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.634919842303364, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5706788324838095, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.125635234803153, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.51881407505361, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9504024327942208, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.117366894852052, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9456923417788594, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4807235112777142, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.4152209078854208, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7184517275207449, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7462387116667943, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8879372679398022, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.17591202657224686, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.987560173509429, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.04919805237384445, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.029971976199051287, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2858708069486842, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.565112634290671, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8247781572190679, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.635266613157525, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.359587772734569, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.141847931876255, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.853009778846918, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6996658996124216, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5808797186536785, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6925446857344661, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0245882753785334, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6747830217086412, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.9773795202288795, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8533036125851282, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.23255735538849448, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6492962460940758, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.16968514944025692, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.781031764400671, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4702831378157812, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.702313380769469, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2570536706430169, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.04473830793776534, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2597760228971981, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2513719603612772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2851675121129309, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0017995964711846, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7274681214867154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9830797153415848, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9431753999482675, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2636026721131559, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.259397023126542, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1469537652632393, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.27783911500597436, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7111492368103987, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.21716281336499393, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.3156356309270514, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8117923844419456, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.836256803643356, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8521898417112304, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.12624863756100912, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9533783012137167, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3605217426967604, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2597760228971981, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2513719603612772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2851675121129309, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0868465173101, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7274681214867154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9830797153415848, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9431753999482675, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8352027519458349, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2567382411229537, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5178619575080317, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.27783911500597436, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7111492368103987, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.21716281336499393, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.929614615502697, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3431989268626451, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.836256803643356, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9929377174070841, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.12624863756100912, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9533783012137167, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3605217426967604, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.697505336006933, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.717945301235468, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6552801240281747, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8350400168007115, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7866651171873043, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5648128323342905, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2096428547374236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10188504920703334, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.810156748884906, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.700557344076436, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.3282720378973716, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5092140893822426, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.971255705934369, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8879372679398022, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06560247072655381, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32937645057966874, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.39906708072258623, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1697442546620355, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8911636289288072, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9089929922805349, enabled: true}
species:
  - id: 53
    best_fitness: 10
    last_improved: 67
    created: 40
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012]
    representative:
      id: 9905
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: gaussian}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.11394142681456926, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.5855301465161218, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.7902474225934384, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.8228616841692333, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.0635008654514333, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.52133940488826, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.5376358232766367, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.19132265226720274, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.4919917471427377, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.2895656911193307, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.08385379339011538, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.5729353039672538, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.8447163938051752, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.1334003192290638, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.6200807006773107, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.8078021038659465, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.3429484697841019, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.20447179348616673, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.4687383478855167, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.28674284866345, enabled: true}
  - id: 103
    best_fitness: 10
    last_improved: 85
    created: 80
    members: [10016, 10019, 10021]
    representative:
      id: 9976
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.4311543473059138, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -4.3423821846517905, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 3.807972477642674, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.4882394850561525, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.9807588231909082, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.7715483177283238, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.8108560350126945, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.3486797153997274, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.9074981168571132, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.7979930822245453, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.7110629997978005, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.7936318586066236, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.02542363844876061, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.1057290708300629, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.4556668646009365, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.5765349414178567, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.414109974647303, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.8329860696851665, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.06292534617889659, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 3.494499769629833, enabled: true}
  - id: 105
    best_fitness: 9.536092717144694
    last_improved: 97
    created: 80
    members: [10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10073]
    representative:
      id: 9936
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.3404971665818976, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.3933681147267603, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 6.292388497904782, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.15588398028594894, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.998609014166981, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.057800971342648444, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.8519369929223832, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.9326372644399379, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.6048105601796228, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.13432355436606364, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.7489756897766222, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.007225765764850234, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.4645351565645983, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.9161602852529228, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.2676963553399496, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.3904627966395918, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.6836847896491594, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.49059914678041905, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.0266568465310288, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.4291934948174112, enabled: true}
  - id: 106
    best_fitness: 10
    last_improved: 85
    created: 80
    members: [10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10096]
    representative:
      id: 9946
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.8247781572190679, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -5.540296414274112, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.2947442607250976, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.1466693351893131, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.0791968686094164, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.6996658996124216, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.6574029714650957, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.0578810463771484, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.7987843007709503, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.02863722196522, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -2.9773795202288795, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.3876222250678011, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.5790478435610729, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.4578982250914215, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.7649721263649216, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.7248604823592311, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.6221980868691881, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.6491132366535362, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.31528982670783123, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.4761326856703256, enabled: true}
  - id: 110
    best_fitness: 6.9754112119746665
    last_improved: 95
    created: 82
    members: [10042, 10043, 10044, 10045, 10046, 10097, 10098]
    representative:
      id: 9956
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.8693307277381614, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -4.448378653434073, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.07587565925031325, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.9711675017765105, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.09865531655512694, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.9830797153415848, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.3785184143766132, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.7938042970229091, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.259397023126542, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.8297836344116462, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.21370217807939915, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.8187241154603866, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.12356807559966436, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.5674039708584244, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.309614667673507, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -3.1862014817597113, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.8521898417112304, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.12624863756100912, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.9533783012137167, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.5618029765383612, enabled: true}
  - id: 123
    best_fitness: 10
    last_improved: 96
    created: 92
    members: [10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056]
    representative:
      id: 9962
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.189698916280236, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.7071373127221965, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 5.380541899722415, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.4737983575335113, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.38969134548189144, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.39892112474538677, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.2543121419626315, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.776725285585759, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.1939696692857551, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.5238414272697125, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.5614637665150553, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.3577649430799437, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.6259148871111582, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.8111257289016751, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 2.4363289122149276, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.1975701437539714, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.5962902537221392, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.5693319986843643, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.47686134568193717, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.14851230173725655, enabled: true}
  - id: 125
    best_fitness: 10
    last_improved: 96
    created: 93
    members: [10057, 10058, 10059, 10060, 10061, 10062]
    representative:
      id: 9971
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.9408923677984105, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -5.064137249699342, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 4.079381417262337, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.2228551611849237, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.0981551323333636, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.6987312277085054, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.216040836590227, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.9498149743963368, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.774584329079509, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.552326989359726, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.4158384726862221, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.7403231743168004, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.7462387116667943, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.6889845202011136, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.25159159368794626, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.3946269477271658, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.7086247099914174, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.41673278795496904, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.8563971204519834, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.166593451875988, enabled: true}
  - id: 131
    best_fitness: 3.6443885800507063
    last_improved: 99
    created: 97
    members: [10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072]
    representative:
      id: 9986
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.5493281428397057, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -3.680210571251322, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 4.293946260827254, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.4809448208686042, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.5000286782722296, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.5960015646226253, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.4105259885900847, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.8620178903935866, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.36246725956863246, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.420183539145495, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.19865510980350995, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.320589803813157, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.37429971520234195, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.019271383787635, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 2.0849558095874827, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.9162260586193857, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.21523455376453188, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.4467916389468951, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.362209785305742, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.05783810460784389, enabled: true}
  - id: 132
    best_fitness: 1.563215409047266
    last_improved: 97
    created: 97
    members: [10074]
    representative:
      id: 9980
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.3404971665818976, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.2955388600703603, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.2861895648307964, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.4097611086965922, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -3.167314501816955, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.8450658149996448, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.665187998391336, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.911799268373815, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.2113896956946661, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.13245001764235564, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.7489756897766222, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.22411758650321378, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.4987815406076046, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.41122917048335617, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.1463227980853008, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.5272166725562353, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.9235013521802955, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.7714603563847026, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.0041153861877623, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.1635413986984096, enabled: true}
  - id: 133
    best_fitness: 10
    last_improved: 97
    created: 97
    members: [10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095]
    representative:
      id: 9967
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.697505336006933, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.38611144810117026, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 4.079381417262337, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.5706788324838095, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.9299460896558356, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.51881407505361, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.8473892352860721, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.117366894852052, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.9456923417788594, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.866070446033193, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -3.4152209078854208, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.232494161066243, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.7462387116667943, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.8879372679398022, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.17591202657224686, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.9829844618117864, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.04919805237384445, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.46609907287749913, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.2858708069486842, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.565112634290671, enabled: true}
  - id: 140
    best_fitness: 0.45210933343002474
    last_improved: 99
    created: 99
    members: [10099]
    representative:
      id: 9999
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.697505336006933, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -4.995490129184417, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.5902893248904912, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.8350400168007115, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.7866651171873043, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.5648128323342905, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.0697421578936126, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.8685175574502351, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.810156748884906, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.700557344076436, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -3.3282720378973716, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.5092140893822426, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.971255705934369, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.8879372679398022, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.06560247072655381, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.32937645057966874, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.04604889729778838, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.1697442546620355, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.8911636289288072, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.9089929922805349, enabled: true}
  - id: 141
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10013, 10014, 10015, 10017, 10018, 10020, 10022]
    representative:
      id: 10013
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.7829036599860055, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -4.864936267563644, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 3.5435645960827897, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.5304405800653789, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.15345775239045428, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.5313457067836214, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.4105259885900847, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.3022045845262514, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.5342747284893368, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.420183539145495, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.6063520281273407, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.6915010596638357, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.1891934856235945, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.1057290708300629, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.6817623468175142, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.598443404600381, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.17743691975060705, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.8559126923965993, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.582032003193905, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.3510871266719935, enabled: true}
champion:
  fitness: 10
  generation: 3
  genome:
    id: 318
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.45549978664454727, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11648892758640583, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.02344116812096586, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.550467692567751, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8836457049589579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.608335278971674, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.37448177024928353, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.262086824409489, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24465603029897842, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.36533242745026984, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.11132362994651457, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.13819322444789006, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1635697225690771, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3847148720792481, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.34037507194934113, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.017501372883495125, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9622692124523813, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7964667052782983, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2715808090300613, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.17670022037887967, enabled: true}
history:
  - [0, 1.9022711387406583, 0.024234356635199173, 0.19574262548106047, 0, 66, 4, 6, 20, 0]
  - [1, 5.434166356439354, 0.13632208813058383, 0.6171748945563846, 0, 165, 7, 6, 20, 0]
  - [2, 6.909509118630157, 0.37867268903168416, 1.0440835799676598, 0, 292, 4, 6, 20, 0]
  - [3, 10, 1.2011827176162764, 2.163089823007073, 0, 318, 4, 6, 20, 0]
  - [4, 10, 2.0266676678257287, 3.018646804097423, 0, 400, 6, 6, 20, 0]
  - [5, 10, 1.9251907011526894, 2.5133240356966717, 0, 500, 4, 6, 20, 0]
  - [6, 10, 2.0002805056299438, 2.385393497708695, 0, 600, 4, 6, 20, 0]
  - [7, 10, 2.2010085007538898, 2.9271091353629597, 0, 700, 7, 6, 20, 0]
  - [8, 10, 2.4818035721073124, 2.9401600274958115, 0, 800, 8, 6, 20, 0]
  - [9, 10, 2.225960523993215, 2.6980780561065614, 0, 900, 6, 6, 20, 0]
  - [10, 10, 2.3087397422152565, 2.7141938388462967, 0, 1000, 7, 6, 20, 0]
  - [11, 10, 2.860860118399777, 3.38612680775197, 0, 1100, 8, 6, 20, 0]
  - [12, 10, 2.7616145067221742, 3.428314901589153, 0, 1200, 10, 6, 20, 0]
  - [13, 10, 3.4250534786563414, 3.5984066992754413, 0, 1300, 10, 6, 20, 0]
  - [14, 10, 2.5985039297506627, 3.0131434505617207, 0, 1400, 9, 6, 20, 0]
  - [15, 10, 2.955476311673073, 3.0856913631690057, 0, 1500, 8, 6, 20, 0]
  - [16, 10, 2.5359576974091715, 3.0585290301305297, 0, 1606, 7, 6, 20, 0]
  - [17, 10, 3.212309949801893, 3.234017606790039, 0, 1700, 9, 6, 20, 0]
  - [18, 10, 3.0445477762662363, 3.4178543706568925, 0, 1800, 9, 6, 20, 0]
  - [19, 10, 2.566732354817424, 3.1784707428680448, 0, 1900, 9, 6, 20, 0]
  - [20, 10, 2.8713997010494268, 3.160479789338698, 0, 2000, 7, 6, 20, 0]
  - [21, 10, 2.2715741727024685, 2.73294026731438, 0, 2100, 7, 6, 20, 0]
  - [22, 10, 2.744269278682672, 2.618833755373068, 0, 2200, 9, 6, 20, 0]
  - [23, 10, 2.7889382489468564, 3.114630854642416, 0, 2300, 11, 6, 20, 0]
  - [24, 10, 2.9632901856178204, 3.1904282824524928, 0, 2400, 10, 6, 20, 0]
  - [25, 10, 3.0895209410711484, 3.4575182792876507, 0, 2500, 10, 6, 20.01, 0.01]
  - [26, 10, 2.656042298873929, 3.220874565195983, 0, 2600, 9, 6, 20, 0]
  - [27, 10, 2.6124813516499574, 2.9192961078379107, 0, 2700, 9, 6, 20, 0]
  - [28, 10, 3.1968378846655074, 3.355832630553377, 0, 2800, 10, 6, 20, 0]
  - [29, 10, 2.8845843658502868, 3.2436670203156224, 0, 2900, 8, 6, 20, 0]
  - [30, 10, 2.7018747402810828, 3.070821945228586, 0, 3000, 10, 6, 20, 0]
  - [31, 10, 2.8595219709872106, 2.97109921541178, 0, 3100, 7, 6, 20, 0]
  - [32, 10, 3.0789911017052636, 2.9964095140585973, 0, 3200, 8, 6, 20, 0]
  - [33, 10, 2.3294423145265726, 2.7992478038567477, 0, 3300, 7, 6, 20, 0]
  - [34, 10, 2.811952657366809, 3.3302079859685607, 0, 3400, 7, 6, 20, 0]
  - [35, 10, 2.77450744716024, 3.0080602593967174, 0, 3500, 7, 6, 20.01, 0.01]
  - [36, 10, 2.6984580270373066, 3.2096157143964077, 0, 3600, 6, 6, 20, 0]
  - [37, 10, 2.248768034536577, 2.7691139216183775, 0, 3700, 5, 6, 20, 0]
  - [38, 10, 2.528541434739598, 3.0597915196093277, 0, 3800, 4, 6, 20, 0]
  - [39, 10, 2.728738210880831, 3.3031975735389363, 0, 3900, 5, 6, 20.02, 0.02]
  - [40, 10, 2.673055570026683, 3.183904708877176, 0, 4000, 7, 6, 20.01, 0.01]
  - [41, 10, 2.540410691869499, 2.8249933580801914, 0, 4100, 8, 6, 20, 0]
  - [42, 10, 2.7583876439152384, 2.9044885406140204, 0, 4200, 9, 6, 20, 0]
  - [43, 10, 2.8055844870197375, 3.19083692845378, 0, 4300, 8, 6, 20, 0]
  - [44, 10, 2.527518014508978, 2.9566219057632486, 0, 4400, 9, 6, 20, 0]
  - [45, 10, 2.1957625600340576, 2.8805392949540773, 0, 4500, 7, 6, 20, 0]
  - [46, 10, 2.4179284910935674, 2.8598008577955043, 0, 4600, 11, 6, 20, 0]
  - [47, 10, 3.037331389963548, 3.056079903973266, 0, 4700, 9, 6, 20, 0]
  - [48, 10, 3.0565802742093626, 3.0717453349298074, 0, 4800, 9, 6, 20, 0]
  - [49, 10, 3.173632548622413, 3.1320220027190078, 0, 4900, 9, 6, 20, 0]
  - [50, 10, 3.1187946040634262, 3.0626599420361047, 0, 5000, 8, 6, 20.01, 0.01]
  - [51, 10, 3.1301167037717024, 3.2469530166752265, 0, 5111, 8, 6, 20, 0]
  - [52, 10, 2.6800348533807896, 3.1487251775618827, 0, 5200, 8, 6, 20.01, 0.01]
  - [53, 10, 2.635477575599424, 3.0688048108255135, 0, 5300, 8, 6, 20, 0]
  - [54, 10, 2.7665547878819274, 3.110989709596083, 0, 5400, 7, 6, 20, 0]
  - [55, 10, 2.7968266830869744, 3.145772240114221, 0, 5500, 8, 6, 20, 0]
  - [56, 10, 3.4117124775948007, 3.3562209874173528, 0, 5600, 9, 6, 20, 0]
  - [57, 10, 3.2590174514964407, 3.4149167141456678, 0, 5700, 7, 6, 20, 0]
  - [58, 10, 2.6882869240125418, 3.0502358396384013, 0, 5800, 8, 6, 20, 0]
  - [59, 10, 2.7546082701209804, 3.1488173714215497, 0, 5900, 11, 6, 20, 0]
  - [60, 10, 2.7271637278526804, 2.9850466222141843, 0, 6000, 10, 6, 20, 0]
  - [61, 10, 3.2825715409505682, 3.4068111115859, 0, 6100, 10, 6, 20, 0]
  - [62, 10, 2.6721605789452587, 3.069001781993251, 0, 6200, 9, 6, 20, 0]
  - [63, 10, 2.9871062180992, 3.3003263336038313, 0, 6300, 10, 6, 20.01, 0.01]
  - [64, 10, 2.8117764900915394, 2.9853152903139772, 0, 6400, 13, 6, 20, 0]
  - [65, 10, 2.9266582801623495, 3.084008443162242, 0, 6500, 8, 6, 20, 0]
  - [66, 10, 2.495784249029146, 3.074546629096516, 0, 6600, 10, 6, 20, 0]
  - [67, 10, 3.1516053891207694, 3.3659314181361517, 0, 6700, 9, 6, 20, 0]
  - [68, 10, 3.198853752833712, 3.233608266081422, 0, 6800, 11, 6, 20, 0]
  - [69, 10, 3.264004703596392, 3.2967840188151016, 0, 6900, 11, 6, 20, 0]
  - [70, 10, 3.149378114231175, 3.2559922728844306, 0, 7000, 11, 6, 20, 0]
  - [71, 10, 3.0626496352263968, 3.386237643399403, 0, 7100, 10, 6, 20, 0]
  - [72, 10, 3.3048735673778866, 3.4182981144205513, 0, 7200, 13, 6, 20, 0]
  - [73, 10, 3.7535090182540682, 3.6822264840942327, 0, 7313, 12, 6, 20, 0]
  - [74, 10, 3.396926841901161, 3.4281567698448616, 0, 7400, 12, 6, 20, 0]
  - [75, 10, 3.6574709817146696, 3.3295759370045332, 0, 7500, 11, 6, 20, 0]
  - [76, 10, 3.5691366859069076, 3.6101625548599356, 0, 7600, 12, 6, 20, 0]
  - [77, 10, 3.4375739767746696, 3.4887697533545854, 0, 7700, 14, 6, 20, 0]
  - [78, 10, 3.36838183767896, 3.5746911590704507, 0, 7800, 12, 6, 20, 0]
  - [79, 10, 3.379691091764082, 3.5665861210865706, 0, 7900, 10, 6, 20, 0]
  - [80, 10, 3.556022277673729, 3.541506579568381, 0, 8000, 13, 6, 20, 0]
  - [81, 10, 3.666789764241364, 3.816245306328003, 0, 8100, 13, 6, 20, 0]
  - [82, 10, 3.414378549395638, 3.7440817256356644, 0, 8200, 17, 6, 20.01, 0.01]
  - [83, 10, 3.1255098429424852, 3.461010064164908, 0, 8300, 11, 6, 19.99, 0]
  - [84, 10, 3.167796368591096, 3.3180162436693528, 0, 8400, 11, 6, 20, 0]
  - [85, 10, 2.8748740830271267, 3.4529152303640083, 0, 8500, 11, 6, 20, 0]
  - [86, 10, 3.200735507829462, 3.485249596176318, 0, 8600, 12, 6, 20, 0]
  - [87, 10, 3.006460322831941, 3.2788802968018564, 0, 8700, 9, 6, 20, 0]
  - [88, 10, 2.9131307126701724, 3.4059854222162205, 0, 8800, 11, 6, 20, 0]
  - [89, 10, 3.07642475106515, 3.5750206155357382, 0, 8900, 8, 6, 20, 0]
  - [90, 10, 2.8836052436025175, 3.285855101746036, 0, 9000, 9, 6, 20, 0]
  - [91, 10, 3.1927834085289755, 3.420006492613957, 0, 9100, 13, 6, 20, 0]
  - [92, 10, 3.101782152876622, 3.2797063253387164, 0, 9200, 14, 6, 20, 0]
  - [93, 10, 2.993728032523921, 3.3550368131813757, 0, 9300, 14, 6, 20.01, 0.01]
  - [94, 10, 2.3955882544315217, 2.8600649341115703, 0, 9400, 10, 6, 20, 0]
  - [95, 10, 3.008770048804705, 3.0497837563708092, 0, 9500, 10, 6, 20, 0]
  - [96, 10, 2.8521821577665754, 3.2812031600722786, 0, 9600, 11, 6, 20, 0]
  - [97, 10, 2.807990228132394, 3.2457043632695077, 0, 9700, 10, 6, 20, 0]
  - [98, 10, 2.825313583819347, 3.297975700895168, 0, 9800, 13, 6, 20, 0]
  - [99, 10, 3.382257851268897, 3.3745933186052, 0, 9900, 14, 6, 20, 0]
# checksum fnv1a64 0c5b1b85706515b3
