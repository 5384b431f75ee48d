taugait_checkpoint: 1
generation: 99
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

rng: 18188691331549208531 3177480105461821233 10554950494390809898 6310761045987691466 53176646458578184 10642869801729601032 3517338179747815744 17970147518398694832 289519401245980627 9616862162127751906 4998603193539097478 12120451847677543701 5701152152310767857 13792051654368945945 17879299166537726937 14955258617599354930 15497115966329889833 6426514540624662740 8351958816520198238 6878052871004651734 4612458204826638365 13866058901000710214 1653253111052803926 8285904334530166393 7662844683289414955 15180674242319986831 11404430012642680188 2715659552934133493 3646961708141836278 13291003024840832222 15545628347093800549 121930828377071082 1761637648217069918 2291161548948820329 17413842071613502353 5545836571043845770 4849179697029739853 2457290176583705812 14351778037394863158 11841595589731412081 14467340717955465916 9512925072218751469 2791651074290319820 7302648366383367517 4329403015269916375 9291943360682130909 8218874173997088603 14804958592803558391 2435506745337296220 16494605473572096062 13652678250367633386 18287999106738976999 2641035687665967878 15637235122033879500 9888714212189756432 2846029006366851463 7836716118365463638 12069412802719588810 5430094100086036213 1292685548708567623 16626498707067884440 8193951525594410460 10769994290458777750 2714634633714964095 11524555037945972336 651410924904445439 17647106198428686925 8818083723472843544 10968039431102976024 15105105583891839731 8962281525942688315 15694746581935673903 841887809303876806 15467816134928117242 18249339164703432207 12284526196499502193 10402727963095051439 5589313328794614339 18324220906949942477 8006529368501389270 12541130467511146496 14701670794304624963 7901231932588194673 9400081502914334492 2984865795817432882 6072504743959261775 8695545563893938456 15681740997412976598 16102283514349082334 18064276252967208438 13442314856429177146 10535330552843759337 11280933732528067373 13196116174299909482 12479252733831633960 2876705549778040131 4130502588309892195 17705777659744773887 6284492056400336629 12482239896585366437 13051158013536247830 10546466173270231767 6219092171867746174 14953863752975825372 9058921560828944634 13056516232203369713 17617394186282663614 17882740701665173929 12416499279499950271 9538109191497519999 1999974006715060462 9611920603033783826 16685591039307340875 5029913529399126462 13685148769827216460 14407628010878506974 5417534616417883878 18119774082644875854 4298929326683350304 7205560633173521795 17635507835207643178 5455111265439222537 13055273842349994415 12243530537276138613 17427654296098540665 14523388418170583157 9952569277554403131 15016514771111659005 3861078086862832002 15757059105478862867 16053290215091443913 11174008236300652017 12891744424030362701 534667002828550573 8981894253929016387 6138787753859670699 2456945210370889097 2747016477212145365 12957415931656379910 3395276038646519378 3983316868664953378 5453095056262674561 711279844567567194 17237024390494614385 14328516044070119501 575885837666136827 13138015833326320320 17054583639971036217 10692115936522591952 17142304076210192018 17747809630469834649 7998935379787497079 6116003737232556664 10262638589938575617 4180878245758073643 6590010534522494261 3451314227217217433 16186823279051945209 13794131852922281041 4425506853174944892 17172264506014624850 96764157633660932 11741299339208642526 10066931505869203894 3681822129745375902 12799543129649048045 1101859242324836823 7878563682390882602 12733571507367814091 7341986757898320968 15039773066234022436 1447272048540258320 996534307234221159 17442606816206098056 3786410138609203863 15977788530359944402 18212264513543204016 14056093085703085751 2014131150702462363 2204280156212660086 1860929688124777171 16468786557533060780 8208038931558748824 687947487624148876 5831840567397766583 15441930093353245781 15865107981946734036 6653964972500634520 8961952744645693290 12642445765746036634 7969610328613310626 3398327563956541896 15458515129283351600 14095364735657627382 11630464450368019711 1071356084046333214 5416672861214672384 14287192112860233596 13255985518147357241 14886866820479835942 4771035057428207748 13859074647126466231 9571846766667979524 6661901272786770177 16716686200683492056 4419020983463742521 8892422120007240756 8736020382198815486 13260128205987051928 17556514273411610609 3712366917962622543 3348572968926217057 16324866820050694099 3058773558365841617 16410846865821309596 1140873236414899880 4650429524414346721 18214327631848225092 2914972446606801350 16020871115009969144 14830176238999999542 11272948674093479749 206555003593509691 8752689940556275747 1737798116408417833 13424445333422511099 16834748206071117928 14114064487725685452 11776331476742993589 8079325579500353131 244164903878925638 4504777022256583702 6712248880444190978 13466773072988517400 17972927817136322660 1849601515279611076 13040680066763067933 1102229957413038603 3998221175894350588 12032886663857447133 846507154409063536 14775452542572952793 17347937959352271392 13830591301722020663 4384500165910849139 324823150412722130 9618378081505088599 17109309525957904416 9744907949314297290 3858642755097535386 12278694386951379328 344411380582738292 3811646259527451284 5838151166340409549 3718260864472775688 6131284684965317182 13660363649838234853 14251807258899431950 3431011159716106057 1368154338623167802 17319583419533978572 18261166924752238830 11340905740611742030 4859658620140990275 4329818159655349727 15208559981343318211 17542945604119438134 1351903403916618480 14602868608950320946 934407332328639804 4226789483254156773 7027207926424072416 8527064478700591738 18061722669327922476 3831096246139904842 9697932855638065868 288974670127974046 11478900494002568726 10558878983750487179 348787335215117501 15126608642033945398 1087643461641857651 12730821231068555736 418211067048143458 5727923616030189865 14458588545787666968 10015054294263790993 1530992526899251731 2927009123218964741 9981005240933283911 2124114253243240124 17618745537149606602 4997315592351521765 16653952044608041961 10458032726414913195 1377310475501473169 2181228091863418457 10432495067290205000 3739524252500364659 18228780527591732337 16686216803643644378 16507916894332146522 9291188769426879828 17382042197971170579 2194300993384088459 6819863931660672301 4362983401274899061 1562771599025953825 10254935686517945040 3180681998618331466 18360186322146863940 12224633446906350389 164
next_genome_id: 10000
next_species_id: 17
threshold: 6
innovations:
  next_node: 13
  next_innovation: 22
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [1, 5, 1], [1, 6, 6], [1, 8, 12], [2, 5, 2], [2, 6, 7], [2, 9, 14], [3, 5, 3], [3, 6, 8], [3, 12, 20], [4, 5, 4], [4, 6, 9], [4, 10, 16], [4, 11, 18], [7, 5, 11], [8, 5, 13], [9, 6, 15], [10, 5, 17], [11, 6, 19], [12, 5, 21]]
  splits: [[0, 5, 7], [1, 5, 8], [2, 6, 9], [3, 5, 12], [4, 5, 10], [4, 6, 11]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.130707790391321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7573591733835792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0222256573263984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.603310524482609, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.33896801856052, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6367779369037652, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3855043851092763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6913862667544166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04821559012505283, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.415045254388244, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1511186849990915, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0761552241745695, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5799415157757066, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7411000132636072, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.353757697903809, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8675897308163574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.21632481780603652, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.20325139219021904, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.648074151980158, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.688568888342935, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8716401432230034, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2765388774637048, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.194863058035021, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4593921866036452, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.362774449772982, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8675897308163574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1072749830349802, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1589239838724248, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.495809878167765, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.817773360973596, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.130707790391321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.20379493050634756, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0222256573263984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1134243039099494, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5366715787726237, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3482384594868493, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5986235320132054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.663756747054667, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3623077450411197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.67564536489488, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.6768619812368337, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.37422599412530433, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5346744219476813, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.697316307909624, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4903917177514163, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8503557519463089, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.0388863360765974, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12940766137047974, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4932448349201213, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.6312582464889775, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.130707790391321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.10508352496720696, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9557870902154062, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.145123537383399, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7525025195283748, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.18016290276355748, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9938960981704221, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.34384398897828317, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23077530318753955, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.415045254388244, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8716401432230034, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.10508352496720696, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.2027460351050494, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7411000132636072, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.362774449772982, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8675897308163574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1072749830349802, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1589239838724248, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.09766200113342657, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.817773360973596, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1511186849990915, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.10508352496720696, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8877930419452781, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.145123537383399, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7525025195283748, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3290003163167599, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9599682594766352, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.34384398897828317, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9748745213592471, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.817773360973596, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8979778673743268, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7827576175905064, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3326500751493593, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.113028430467994, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.086627723196597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3681398880598672, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.31732745689411646, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4169107268215806, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.43195717875817286, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.699971352318981, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3404649466656613, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8892940460506047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9672451694043607, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.757892019237468, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5385474383318023, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6367779369037652, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3914675978266119, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4749543988878122, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3858892729870536, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.699971352318981, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1848709598847793, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6195420118514753, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.187052619550615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.757892019237468, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4903917177514163, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3681398880598672, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5695408364319499, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8633430549035406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04821559012505283, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.688568888342935, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1848709598847793, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0120685514201981, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9672451694043607, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.757892019237468, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.428828338063985, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.33154071774418475, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5695408364319499, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9280631873778977, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5751331640177964, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.688568888342935, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8716401432230034, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9167730269949365, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.2027460351050494, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7411000132636072, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.33896801856052, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8675897308163574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5753260035421448, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1589239838724248, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04821559012505283, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.415045254388244, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8716401432230034, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09505016202754502, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.2027460351050494, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1810790298632914, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.33896801856052, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8675897308163574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3855043851092763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1589239838724248, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.09766200113342657, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.817773360973596, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1848709598847793, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7573591733835792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0222256573263984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.617403727995054, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.884315547890691, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8503557519463089, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5170481078671947, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7066837063535929, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2003117500917244, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.42997298727861, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5403133699948055, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7573591733835792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0222256573263984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4876984065568006, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9305173088803893, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.010727547402430981, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3855043851092763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8025385555074243, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04821559012505283, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.415045254388244, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6493967029341177, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8892940460506047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6924469165361438, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7411000132636072, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.362774449772982, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8675897308163574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1072749830349802, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1589239838724248, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.648074151980158, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.817773360973596, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1511186849990915, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7573591733835792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0222256573263984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.603310524482609, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.33896801856052, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6367779369037652, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22322860678822337, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.20325139219021904, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.006511094945576779, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.9009100167540165, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2739758633387388, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0120685514201981, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7344488346290785, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7411000132636072, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5842667888739157, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3681398880598672, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3914675978266119, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.34995034236629574, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.006511094945576779, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.688568888342935, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.445906063147886, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.37048298454164863, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.304283114643338, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.603310524482609, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.884315547890691, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.25004052069370597, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5170481078671947, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6913862667544166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.10785440826689177, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.6312582464889775, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.986216616376719, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1198872184075064, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6924469165361438, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.010763064762565, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.647452648797687, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6367779369037652, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.171542106785672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.0258487684611729, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.0720872205937898, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 7.989506513060508, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1848709598847793, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6488508956517202, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0222256573263984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.603310524482609, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1517399915761968, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3681398880598672, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3914675978266119, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5595734265994512, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7671883058305982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4624870709019604, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2194661324828213, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8892940460506047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6924469165361438, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.986913492508469, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.283990132487199, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6367779369037652, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.171542106785672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7944569073533476, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.648074151980158, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 7.5963623419227, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.130707790391321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4057911522084095, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.209767932320366, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7411000132636072, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.33896801856052, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.011869026127755866, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22322860678822337, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.20325139219021904, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6080462055881894, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.688568888342935, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.519449097465087, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6195420118514753, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3875513955519838, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8206016087369752, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4903917177514163, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3681398880598672, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3914675978266119, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.17132252590741603, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04821559012505283, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.817773360973596, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1848709598847793, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0120685514201981, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9672451694043607, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1960235568789375, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.428828338063985, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18465928575910878, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5695408364319499, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9280631873778977, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.46822874601528863, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.688568888342935, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1848709598847793, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.698742527875565, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9672451694043607, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.757892019237468, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.428828338063985, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3408472045176042, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5695408364319499, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9280631873778977, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7165717305432442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 7.431097835275542, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.130707790391321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6488508956517202, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0222256573263984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.176168080761699, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.831494240655065, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07058460883094186, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9938960981704221, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6913862667544166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.648074151980158, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.67564536489488, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1511186849990915, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.10508352496720696, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1842585749892849, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7411000132636072, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.6613124247845517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8675897308163574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1072749830349802, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.60597676515174, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.648074151980158, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.252158803080124, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6864824934951015, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0541781846116716, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5346744219476813, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8690310252280213, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6202463887158953, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37161667406170484, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5986235320132054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4608867123445736, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04821559012505283, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.547318874288451, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8716401432230034, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.10508352496720696, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4831039917793842, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7411000132636072, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8198441196892468, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.35163738911335374, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6664375841140018, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8113214029922042, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.46822874601528863, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.814446147316937, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.223261862382089, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.10508352496720696, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6387447082463615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.145123537383399, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7525025195283748, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3290003163167599, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5381079056707694, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.34384398897828317, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1363719002300152, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.47216609276669, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.130707790391321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3542800669836663, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9672451694043607, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.603310524482609, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8333079539173696, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2259288418315994, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5695408364319499, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9280631873778977, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04821559012505283, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.854909068038821, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1708996351109047, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.27942516090864644, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9672451694043607, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.617403727995054, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4903917177514163, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3681398880598672, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.951117302031594, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.600535368183519, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.10785440826689177, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.699971352318981, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8716401432230034, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2363053597467526, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1842585749892849, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0305732556358196, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.362774449772982, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8675897308163574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7860440447002395, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7098437327812431, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.648074151980158, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.470237339991128, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2194661324828213, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8950794063011658, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4502078955609297, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.667808774824477, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.7320223256520424, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1850433506596399, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7742707927924046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6411381091697592, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.199700246732361, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.649252233205751, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1708996351109047, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.37048298454164863, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4502078955609297, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.7258555521349863, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.884315547890691, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1850433506596399, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5170481078671947, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.09740110615975478, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.10785440826689177, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.649252233205751, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1848709598847793, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11640228318263673, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.557758567737334, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.603310524482609, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.884315547890691, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.38461221722047184, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3855043851092763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7066837063535929, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4027200528314845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.6312582464889775, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.660617905162031, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6488508956517202, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0222256573263984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1134243039099494, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6149101326697055, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37161667406170484, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5986235320132054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5746117947438256, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0882751855448274, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.339964583966322, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1511186849990915, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4157160521188548, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.5631823645026706, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7411000132636072, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.498465812323923, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0754561295791227, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22322860678822337, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.20325139219021904, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.006511094945576779, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.688568888342935, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9790432481114442, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4284243520538373, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4502078955609297, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.7616477216944775, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8885349853710798, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4833443466572377, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7742707927924046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3465141071431783, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.648074151980158, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.649252233205751, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8716401432230034, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.10508352496720696, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.832887938967566, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7411000132636072, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6537463005969206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.184483649470001, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1072749830349802, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4790947906586921, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.09766200113342657, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.817773360973596, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.130707790391321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.46655540331443224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8047900643512085, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.09900425516649, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.33896801856052, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6367779369037652, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3855043851092763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6411381091697592, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04821559012505283, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 7.128215826446044, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1511186849990915, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7469848849657237, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1842585749892849, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.010763064762565, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.884315547890691, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8675897308163574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7860440447002395, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5059485126656533, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.648074151980158, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.33869287494542744, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.130707790391321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.10930756532410324, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.33439777736721676, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6507634522915013, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4903917177514163, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6367779369037652, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3855043851092763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7989014595794602, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04821559012505283, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.054974103189649, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.130707790391321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7573591733835792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.870573553863303, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.603310524482609, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.33896801856052, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6367779369037652, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5170481078671947, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0522095781919574, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.10785440826689177, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.415045254388244, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.130707790391321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7573591733835792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0222256573263984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.603310524482609, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7784631133071147, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4800941230724788, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9340996788726654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6913862667544166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23077530318753955, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.57339370967273, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3459620991796934, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8950794063011658, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4502078955609297, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.010763064762565, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.884315547890691, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1850433506596399, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7742707927924046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.34995034236629574, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.648074151980158, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.31963949832081, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.519449097465087, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7275297739538965, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.719143553885207, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.010763064762565, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4903917177514163, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07058460883094186, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9938960981704221, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6913862667544166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.0720872205937898, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.517366896430163, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8448713539086974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7761521376753436, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3326500751493593, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10294170710359307, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.61709586520727, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1850433506596399, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5195411557343295, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10359955471313803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2857293326742982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.356873932129251, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8448713539086974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7573591733835792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3326500751493593, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5122422731499463, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.820825477717529, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1850433506596399, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.45778448399032934, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10359955471313803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2857293326742982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.251668035129171, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3823095580420972, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7573591733835792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.482006560181084, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6348664713378791, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9937880604405755, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1850433506596399, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4336408449746638, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10359955471313803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2857293326742982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.251668035129171, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1923088753243722, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7573591733835792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3899391561622414, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.155210788516046, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.61709586520727, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.35794082827482143, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1706221769663974, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.06333143515157466, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2857293326742982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.237589988742628, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8448713539086974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7573591733835792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.344953334438516, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6348664713378791, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.61709586520727, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1850433506596399, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2441875737710426, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10359955471313803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2857293326742982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.206201024556146, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8448713539086974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7573591733835792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3326500751493593, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6348664713378791, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.61709586520727, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3195562667591837, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5195411557343295, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8779290595113542, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2857293326742982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.251668035129171, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8448713539086974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.03601737314158593, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3326500751493593, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6348664713378791, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.61709586520727, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1850433506596399, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.341562534006733, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10359955471313803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.03937386823563904, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.251668035129171, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8448713539086974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2354279997463361, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3326500751493593, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0810448862670371, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.602723048703975, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1850433506596399, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.2951556828337614, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3411057977728464, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.3646539990393602, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.251668035129171, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6866023603343796, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7573591733835792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8453988510881896, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6348664713378791, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.61709586520727, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4739266361332481, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5195411557343295, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.30716492494898695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2857293326742982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3823938403685303, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8448713539086974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5675198135076482, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3716022216021386, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1890000100582112, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.61709586520727, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1850433506596399, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1904309365279278, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10359955471313803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2857293326742982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.251668035129171, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8448713539086974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5006197108098985, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3326500751493593, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7011635238916236, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.13898364169069266, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1850433506596399, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5195411557343295, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10359955471313803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2857293326742982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.251668035129171, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8448713539086974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6256035234730475, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3326500751493593, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6348664713378791, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.61709586520727, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1850433506596399, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5195411557343295, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10359955471313803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8691083746468371, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.251668035129171, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8448713539086974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7573591733835792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3326500751493593, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.09588425453597793, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.61709586520727, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1850433506596399, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5195411557343295, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.14056599785566884, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8938994926383055, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.762477594390269, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8448713539086974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0128782145671489, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3326500751493593, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6348664713378791, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7811902708132474, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1850433506596399, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.255344961869646, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10359955471313803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1772652253166118, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.813350827529573, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1302729046966382, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7573591733835792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3326500751493593, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.116759066220576, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.61709586520727, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1850433506596399, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.0141953372376813, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10359955471313803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2857293326742982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.251668035129171, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8448713539086974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.35208066166782953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3326500751493593, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5889892765405639, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1341381002444972, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8377242282366457, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5195411557343295, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10359955471313803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2857293326742982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.633744625419925, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8448713539086974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7573591733835792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3326500751493593, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3489492334603685, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.61709586520727, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6877597346957933, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5195411557343295, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.14395875381413392, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2857293326742982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.977817240860498, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8448713539086974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.21442987416339476, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3326500751493593, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6348664713378791, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.61709586520727, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1850433506596399, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5195411557343295, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10359955471313803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5621143414736691, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.251668035129171, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7797363989614507, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7573591733835792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3326500751493593, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6348664713378791, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.61709586520727, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1850433506596399, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9892518428032677, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10359955471313803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2857293326742982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.251668035129171, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.802738873205503, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7573591733835792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3326500751493593, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6348664713378791, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8437509550746864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1850433506596399, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5195411557343295, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10359955471313803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2233536074674545, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.251668035129171, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8448713539086974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7573591733835792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1270230098952103, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3529694245583093, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6653190971087137, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1850433506596399, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5195411557343295, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.06401830408102724, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2857293326742982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.251668035129171, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8448713539086974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0499546254030114, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3326500751493593, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6348664713378791, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.61709586520727, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1850433506596399, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5195411557343295, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10359955471313803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.122091919580269, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1471201824107271, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.021614873736722, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7573591733835792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3326500751493593, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6348664713378791, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.61709586520727, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5528496288203367, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5195411557343295, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.14398307626090448, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2857293326742982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.251668035129171, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8448713539086974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8185329034431119, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7100555346324937, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6348664713378791, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.61709586520727, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8072725439254786, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5723721154585824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10359955471313803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1479945928052289, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.251668035129171, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8448713539086974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7573591733835792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3326500751493593, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6348664713378791, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.61709586520727, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7254158794164884, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5195411557343295, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10359955471313803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2857293326742982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.251668035129171, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8448713539086974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7573591733835792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3326500751493593, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6348664713378791, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.61709586520727, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8026386531786565, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5195411557343295, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10359955471313803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2857293326742982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.647716495818278, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8448713539086974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7573591733835792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.371213532802198, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6348664713378791, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.61709586520727, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1850433506596399, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5195411557343295, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10359955471313803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2857293326742982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.029938240287627, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8448713539086974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7573591733835792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3326500751493593, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6348664713378791, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.908239220633683, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6328780592826148, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5195411557343295, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10359955471313803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2857293326742982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.251668035129171, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6904074200916634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1809692169475774, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3326500751493593, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13070879315389494, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.61709586520727, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.11235857634041746, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5195411557343295, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10359955471313803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2857293326742982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.251668035129171, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8448713539086974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7573591733835792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8617626578901996, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6348664713378791, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.3286448150767804, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1850433506596399, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5195411557343295, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10359955471313803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2857293326742982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.251668035129171, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.614304880936961, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7573591733835792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3326500751493593, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6348664713378791, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.018966617637367, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1850433506596399, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5195411557343295, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10359955471313803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.127446173648476, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.251668035129171, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8448713539086974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7573591733835792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3326500751493593, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6348664713378791, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.61709586520727, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14108291939963066, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5195411557343295, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10359955471313803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2857293326742982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.251668035129171, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8448713539086974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7573591733835792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3326500751493593, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6272636970951521, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.733203331002074, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1850433506596399, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5195411557343295, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10359955471313803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2857293326742982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.251668035129171, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8448713539086974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7573591733835792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3326500751493593, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5265786130466589, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.61709586520727, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1850433506596399, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5195411557343295, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8726926411011335, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2857293326742982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.251668035129171, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.318593762662148, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7573591733835792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3326500751493593, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6348664713378791, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.20878184798251365, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.48827615206296027, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.298077232248526, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10359955471313803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2857293326742982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.877623407032437, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6582720527920372, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7573591733835792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4665848241036183, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6348664713378791, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.61709586520727, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20240507021321963, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5195411557343295, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10359955471313803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2857293326742982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.251668035129171, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8448713539086974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6322573857510622, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3326500751493593, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6348664713378791, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.61709586520727, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1850433506596399, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5471578054984654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10359955471313803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5348725875733982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.3208485784237185, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8448713539086974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7573591733835792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3984726510333303, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6348664713378791, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.269387713040439, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5075895294709989, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5195411557343295, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9403571153821062, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2857293326742982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.251668035129171, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8448713539086974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8473785583119444, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3326500751493593, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3803166700378833, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.61709586520727, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3833553239683841, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5195411557343295, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10359955471313803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2857293326742982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.251668035129171, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2777575771139338, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7573591733835792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3326500751493593, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3647931071419507, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.61709586520727, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1850433506596399, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5195411557343295, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.45396147455474994, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2857293326742982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.251668035129171, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8448713539086974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7573591733835792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3326500751493593, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6348664713378791, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.61709586520727, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06135686899938064, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5195411557343295, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3627075832121459, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.26788484487390396, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.251668035129171, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8448713539086974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7573591733835792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.248733200528968, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6348664713378791, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.61709586520727, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1850433506596399, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5195411557343295, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10359955471313803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2857293326742982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.425277699788856, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4082812714355968, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7573591733835792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3326500751493593, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6348664713378791, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.61709586520727, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1850433506596399, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7720952497311306, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5101442273638788, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2857293326742982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.251668035129171, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.354654303900016, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7573591733835792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.5269201696247237, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6348664713378791, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.07670903026673304, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1850433506596399, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9951875139879673, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10359955471313803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8876154640694645, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.235510554536798, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.574652928960801, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2304788129200561, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3326500751493593, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6348664713378791, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.61709586520727, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1887799022933776, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5195411557343295, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10359955471313803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2857293326742982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.251668035129171, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8448713539086974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8800073486631259, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3326500751493593, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6348664713378791, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.61709586520727, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1368060894321899, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5195411557343295, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10359955471313803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2857293326742982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.251668035129171, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.577986851454914, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7573591733835792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3326500751493593, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6348664713378791, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.016195001104874, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1850433506596399, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5195411557343295, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10359955471313803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7735903858410187, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.967708893594384, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8448713539086974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7573591733835792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.5599577410971266, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6348664713378791, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.61709586520727, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7652970479364791, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5195411557343295, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0371410427108165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5910459586994983, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.251668035129171, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8448713539086974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7573591733835792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.268930082912994, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6348664713378791, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1827847937161371, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1850433506596399, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8091267409837166, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10359955471313803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2857293326742982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.251668035129171, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8448713539086974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7573591733835792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3326500751493593, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6348664713378791, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5945701239413079, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8266995948725206, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.07837249204220598, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10359955471313803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0301850116628235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.251668035129171, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8448713539086974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6682731383083014, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3326500751493593, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6348664713378791, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.61709586520727, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1850433506596399, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5195411557343295, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5539311795704858, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2857293326742982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.251668035129171, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 26
    created: 0
    members: [9900, 9901, 9902, 9903, 9904, 9905, 9906, 9907, 9908, 9909, 9910, 9911, 9912, 9913, 9914, 9915, 9916, 9917, 9918, 9919, 9920, 9921, 9922, 9923, 9924, 9925, 9926, 9927, 9928, 9929, 9930, 9931, 9932, 9933, 9934, 9935, 9936, 9937, 9938, 9939, 9940, 9941, 9942, 9943, 9944, 9945, 9946, 9947, 9948, 9949, 9950, 9951, 9952, 9953, 9954, 9955, 9956, 9957, 9958, 9959, 9960, 9961, 9962, 9963, 9964, 9965, 9966, 9967, 9968, 9969, 9970, 9971, 9972, 9973, 9974, 9975, 9976, 9977, 9978, 9979, 9980, 9981, 9982, 9983, 9984, 9985, 9986, 9987, 9988, 9989, 9990, 9991, 9992, 9993, 9994, 9995, 9996, 9997, 9998, 9999]
    representative:
      id: 9891
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.1848709598847793, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.6195420118514753, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.9724135826513071, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.757892019237468, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.4903917177514163, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.07575838560211468, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.6979994913153864, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.34995034236629574, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.19639542564275542, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 5.817773360973596, enabled: true}
champion:
  fitness: 10
  generation: 26
  genome:
    id: 2692
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8047683314115104, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0159416726435766, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.2700408031682655, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.7507907177919315, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.658281398042144, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.40349255910497583, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.15129421176999752, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6418346886271593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9986629290284377, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1101885076303386, enabled: true}
history:
  - [0, 0.00017073906702832014, 1.7203351579230171e-06, 1.698750314212937e-05, 0, 38, 1, 6, 10, 0]
  - [1, 0.0011603337960200983, 1.3311699835774318e-05, 0.00011652494245335953, 0, 184, 1, 6, 10, 0]
  - [2, 0.1334023861372791, 0.001534643929932983, 0.013356052856953923, 0, 234, 1, 6, 10.01, 0.01]
  - [3, 0.4611585887199127, 0.006110057924840584, 0.047644579106079936, 0, 328, 1, 6, 10, 0]
  - [4, 0.4611585887199127, 0.004613611949899036, 0.0458845010299793, 0, 400, 1, 6, 10.02, 0.02]
  - [5, 0.7073491956619586, 0.018184728058877355, 0.10499505455688779, 0, 523, 1, 6, 10, 0]
  - [6, 0.7073491956619586, 0.009111629677174604, 0.07187961058055749, 0, 600, 1, 6, 10, 0]
  - [7, 5.462830919463056, 0.12463527051913129, 0.6883640790836341, 0, 714, 1, 6, 10.01, 0.01]
  - [8, 5.462830919463056, 0.056459459566041474, 0.5436660140892383, 0, 800, 1, 6, 10, 0]
  - [9, 5.462830919463056, 0.060741325063514935, 0.5458127089125688, 0, 900, 1, 6, 10, 0]
  - [10, 5.462830919463056, 0.05516733028670413, 0.5435131773589363, 0, 1000, 1, 6, 10, 0]
  - [11, 5.462830919463056, 0.06027020742189407, 0.5458423583078214, 0, 1100, 1, 6, 10, 0]
  - [12, 5.462830919463056, 0.06770719594676312, 0.557538681615113, 0, 1200, 1, 6, 10.01, 0.01]
  - [13, 6.238553585396507, 0.13465983735894865, 0.8277841519121182, 0, 1310, 1, 6, 10, 0]
  - [14, 6.238553585396507, 0.09012003272500137, 0.6745230756818819, 0, 1400, 1, 6, 10, 0]
  - [15, 6.238553585396507, 0.11000515259376142, 0.7092793605239684, 0, 1500, 1, 6, 10, 0]
  - [16, 6.238553585396507, 0.06649755480739074, 0.6209071552609509, 0, 1600, 2, 6, 10, 0]
  - [17, 6.238553585396507, 0.1282019106344224, 0.7655453252948273, 0, 1700, 1, 6, 10, 0]
  - [18, 6.238553585396507, 0.09733517889906952, 0.6583007909567828, 0, 1800, 1, 6, 10, 0]
  - [19, 9.504558584035573, 0.24148979623798472, 1.3167326794651135, 0, 1997, 1, 6, 10, 0]
  - [20, 9.504558584035573, 0.17408626027894447, 1.033364850372703, 0, 2000, 1, 6, 10, 0]
  - [21, 9.504558584035573, 0.1824687229892344, 1.0891698620478691, 0, 2100, 1, 6, 10, 0]
  - [22, 9.504558584035573, 0.21295641552727815, 1.1223364057334595, 0, 2200, 1, 6, 10, 0]
  - [23, 9.512768048536765, 0.32699140196739196, 1.4238260457786773, 0, 2363, 1, 6, 10, 0]
  - [24, 9.512768048536765, 0.24920411793277375, 1.0845888783297777, 0, 2400, 1, 6, 10, 0]
  - [25, 9.512768048536765, 0.4250460078370071, 1.557131272776801, 0, 2500, 1, 6, 10, 0]
  - [26, 10, 0.5414737498866007, 1.765482098863836, 0, 2692, 1, 6, 10, 0]
  - [27, 10, 0.5967426136931135, 1.6829448024730795, 0, 2700, 1, 6, 10, 0]
  - [28, 10, 0.5278721605814204, 1.4241739525229693, 0, 2800, 1, 6, 10, 0]
  - [29, 10, 0.6541051917868045, 1.520382710381588, 0, 2900, 1, 6, 10, 0]
  - [30, 10, 1.0711591328459642, 2.3473801501132807, 0, 3000, 1, 6, 10, 0]
  - [31, 10, 1.2691354377796036, 2.6648022097791295, 0, 3100, 1, 6, 10, 0]
  - [32, 10, 0.7691242297589116, 1.9487448376313048, 0, 3200, 1, 6, 10, 0]
  - [33, 10, 0.8675342637841689, 2.0763756916623795, 0, 3300, 1, 6, 10.01, 0.01]
  - [34, 10, 1.1767591119883576, 2.2249660192063034, 0, 3400, 2, 6, 10, 0]
  - [35, 10, 1.4309552008971045, 2.8597825583869816, 0, 3500, 1, 6, 10, 0]
  - [36, 10, 0.8985457899146193, 2.2350123786265232, 0, 3600, 1, 6, 10.01, 0.01]
  - [37, 10, 0.6269254663069421, 1.7809449455181223, 0, 3700, 1, 6, 10, 0.03]
  - [38, 10, 0.981287658639118, 2.14052174239222, 0, 3800, 1, 6, 10, 0]
  - [39, 10, 1.053436628533803, 2.1406658285421507, 0, 3900, 1, 6, 10, 0]
  - [40, 10, 1.0759747991335873, 2.214923473831319, 0, 4000, 1, 6, 10, 0]
  - [41, 10, 1.3696713778408738, 2.492782172023412, 0, 4100, 1, 6, 10, 0]
  - [42, 10, 1.1056233949799892, 2.4340765256258377, 0, 4200, 1, 6, 10, 0]
  - [43, 10, 0.996531969254297, 2.3213738929563346, 0, 4300, 1, 6, 10, 0]
  - [44, 10, 1.1574954801174095, 2.5113816479208855, 0, 4400, 1, 6, 10, 0]
  - [45, 10, 1.301538559722434, 2.613763435077927, 0, 4500, 1, 6, 10, 0]
  - [46, 10, 1.2496166515955418, 2.6255299100033387, 0, 4600, 1, 6, 10, 0]
  - [47, 10, 1.3567314988927632, 2.758158700463072, 0, 4700, 1, 6, 10, 0]
  - [48, 10, 1.5427967245420389, 2.7570652333545977, 0, 4800, 1, 6, 10, 0]
  - [49, 10, 1.4047939441802877, 2.721583025545064, 0, 4900, 2, 6, 10, 0]
  - [50, 10, 1.3848120854182835, 2.7015288740078596, 0, 5000, 1, 6, 10, 0]
  - [51, 10, 1.4412219653668068, 2.5245313060909416, 0, 5100, 1, 6, 10, 0]
  - [52, 10, 1.0788050674123653, 2.206438233035062, 0, 5200, 1, 6, 10, 0]
  - [53, 10, 1.3077185919486147, 2.210673198762998, 0, 5300, 1, 6, 10, 0]
  - [54, 10, 1.590383717826996, 2.5622454068639766, 0, 5400, 1, 6, 10.01, 0.01]
  - [55, 10, 1.2255125088349752, 2.2797037250167778, 0, 5500, 1, 6, 10, 0]
  - [56, 10, 1.52447396714399, 2.5982021903266763, 0, 5600, 1, 6, 10, 0]
  - [57, 10, 1.555395761718073, 2.55065815320839, 0, 5700, 1, 6, 10, 0]
  - [58, 10, 1.2963367067807794, 2.423221997924648, 0, 5800, 1, 6, 10, 0]
  - [59, 10, 0.9116940970794544, 1.917365178834992, 0, 5900, 1, 6, 10, 0]
  - [60, 10, 1.0041571195591763, 2.181948508577005, 0, 6000, 2, 6, 10, 0]
  - [61, 10, 1.6607615103100457, 2.7332972811126015, 0, 6100, 1, 6, 10, 0]
  - [62, 10, 0.881184834174628, 2.11100188362516, 0, 6200, 1, 6, 10.01, 0.01]
  - [63, 10, 1.0697898817548568, 1.8745998988370893, 0, 6300, 1, 6, 10, 0]
  - [64, 10, 0.7769870840743769, 1.7765243533287027, 0, 6400, 1, 6, 10, 0]
  - [65, 10, 1.2693662003669222, 2.0800255803465046, 0, 6500, 2, 6, 10, 0]
  - [66, 10, 1.6896655657099788, 2.7683154720047987, 0, 6600, 1, 6, 10, 0]
  - [67, 10, 1.5511476018865926, 2.8700991247297085, 0, 6700, 1, 6, 10, 0]
  - [68, 10, 1.4754366289696068, 2.6281444702293917, 0, 6800, 1, 6, 10, 0]
  - [69, 10, 1.4747461718575587, 2.5874601153175365, 0, 6900, 1, 6, 10, 0]
  - [70, 10, 1.1629116366912777, 2.4186243180607394, 0, 7000, 1, 6, 10, 0]
  - [71, 10, 1.1351825569162133, 2.2236351884169543, 0, 7100, 1, 6, 10, 0]
  - [72, 10, 1.4096542037266326, 2.575880998176927, 0, 7200, 1, 6, 10, 0]
  - [73, 10, 1.2185862634146707, 2.449747026301623, 0, 7300, 2, 6, 10, 0]
  - [74, 10, 1.5648584000004246, 2.7456709231105862, 0, 7400, 1, 6, 10, 0]
  - [75, 10, 1.0103647491724, 2.2202090611489833, 0, 7500, 1, 6, 10.01, 0.01]
  - [76, 10, 2.089044604642411, 3.192237593589752, 0, 7600, 2, 6, 10, 0]
  - [77, 10, 1.3182009934207355, 2.6504972428861384, 0, 7700, 1, 6, 10, 0]
  - [78, 10, 1.1447122826650364, 2.212962725599721, 0, 7800, 2, 6, 10, 0]
  - [79, 10, 1.4314120782147575, 2.7232072879757414, 0, 7900, 2, 6, 10, 0]
  - [80, 10, 2.0784401510307866, 3.069945489270356, 0, 8000, 1, 6, 10, 0]
  - [81, 10, 2.1207218437173534, 3.2975159001534213, 0, 8100, 2, 6, 10, 0]
  - [82, 10, 2.7847596313334178, 3.4642335961428494, 0, 8200, 1, 6, 10, 0]
  - [83, 10, 1.9086041063389416, 2.994100800413484, 0, 8300, 2, 6, 10, 0]
  - [84, 10, 2.1176123967089096, 2.9963058132051823, 0, 8400, 3, 6, 10, 0]
  - [85, 10, 1.8670508489048288, 2.607086843808569, 0, 8500, 1, 6, 10, 0]
  - [86, 10, 1.8541367725549147, 2.9486861433085347, 0, 8600, 2, 6, 10, 0]
  - [87, 10, 2.2768029757025015, 3.338368468897922, 0, 8700, 3, 6, 10, 0]
  - [88, 10, 2.753096792953001, 3.304516594387693, 0, 8800, 1, 6, 10, 0]
  - [89, 10, 2.2362816823912763, 3.3719231269578076, 0, 8900, 1, 6, 10, 0]
  - [90, 10, 2.278751748479506, 3.3746015657613815, 0, 9000, 1, 6, 10, 0]
  - [91, 10, 2.5767079291396247, 3.47166123423349, 0, 9100, 1, 6, 10, 0]
  - [92, 10, 2.7116964698448864, 3.6023042314237195, 0, 9200, 1, 6, 10, 0]
  - [93, 10, 2.676591918285729, 3.4620989930132313, 0, 9300, 1, 6, 10, 0]
  - [94, 10, 2.4826499120230703, 3.500203472821011, 0, 9400, 1, 6, 10, 0]
  - [95, 10, 2.215978275588471, 3.37554008197625, 0, 9500, 1, 6, 10, 0]
  - [96, 10, 2.2556923280854764, 3.1654685678173897, 0, 9600, 1, 6, 10, 0]
  - [97, 10, 2.6081042659462357, 3.3896235092854483, 0, 9700, 2, 6, 10.01, 0.01]
  - [98, 10, 2.4634536528119937, 3.441502273573975, 0, 9800, 3, 6, 10, 0]
# checksum fnv1a64 3f65f4922315a0b2
