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

rng: 4200410319856977503 7109629208813727318 498684148157636298 6496859989874374904 4787871265278387292 2240170889830199735 8038405325979749818 13686430608266235094 1420743396607534908 13029243515016676181 2713673037160940245 7446539523137516285 16297230504208657465 667036678617541707 12401721763182310489 1163515374062667810 2889506578601192240 10476667897984534703 3907872316831227620 5510557343004992666 9168816702482922724 16951971316162483258 18430866121680127871 17956929124382106882 17380875339541525039 8562736356854679403 17424132364207953331 7209724281008399854 9715405372993129013 9548948444039192774 16659337320145245205 2403498549048585692 16923580275552543736 7058786928886929159 204989646403012702 9992627646105848568 7912308270231701310 8288707253342186886 1142826497212391389 9583033193883947703 8796686446681547397 13184518772105866786 7731450501977048523 6037012188478135096 17766233917510852290 17029537556024267030 2796830005990191182 6655278119913184707 7076342514730071763 14023077459049568393 5263959334379502749 3207927400809164345 11677525492822295895 9991633403297627562 5385870436826506168 4646085527226631166 17329333545864653034 6874311862190732050 4137941528582047474 30122382688136603 7380448404316968596 170648858852042325 3606795501469672393 2214107671883042741 971241171331865460 16901689653722909872 17505856180006706914 5610482198675895128 2003187681746302112 11986570672980407075 10118205177963886499 10169699346282517529 1155401592103746293 14741167270447801551 13866394127951349592 17381348630266409314 14777666166376864781 10097267857444988782 11838634604139356256 6362342740485639727 5326183793192112779 3631101121675937234 13600542510825625561 5664172063294494565 14671560350769325463 14491187299184853835 3204348832400587164 13354667841567702075 1854265287228327860 12473904272690117797 2771574239095040893 571391596537588086 12536540353034840745 418441679270909620 5540003686961169272 14894889561949439375 3463797729531634170 9217783939744513762 16186096748421448548 6556987496721381238 15323135651949168505 2586292329162249371 688512347035546931 10301254003547453923 8941138910900205517 6837378155508458564 5891128498842795246 12201484688444827430 8488153054994163597 2811221640731104535 5761369761846673532 16223286129927242193 14811238802232039459 704528326631967377 11039067642244758127 4359905907022915952 11498901129006955656 2148034288489351676 9252494651640025606 15512580385916801972 11077722252365729176 2598590115611317981 18351015847935223361 12249612715995431162 17528822115337573746 9561083523267967076 706816412118994258 1809539466670829631 2076777401239235988 18282790381331111213 10925762793919385417 1631182654554456367 11468203647515721117 14460512622009419287 4146335888565353950 4446310688261632795 6978290520618655464 13367090228382117767 4578426511812976729 7010648022451423379 5657998722013206407 11463059442351522623 11132165293352519952 14350867291105517887 10653255110945711645 13868118618134345333 15770120009459891385 15508235922975791809 16697849217529859986 12791281058201981341 1951759021811419106 9374927770134751030 10881960991098083057 3630067209058928331 4383122460788082619 18380405924816324218 12244166706115016232 13126171845565930439 16839406386751454526 17825329642896706331 7659647319004861034 591682363281324856 2340729255216172186 8452597204987504869 7686577495026449341 13893564917341214272 15335269209579414411 4797963325954007699 1200519482054769684 12512253723052628250 3143788925843975743 9025420827366740172 1696594662159051246 13984574859886727423 17733620517934621582 8563714163742186974 14078774440962646587 4420328386137812209 4247743316061983833 13484231173751546246 11203945607227582426 12249608520302338086 9870302788056442997 11832371874849904363 8413766039745270692 10928341479049838621 14957495645343707601 9166627660843912020 8352942887358622140 2113578286620880806 840944298070567929 4306189209673747430 2076318509513958916 4496270342162071433 6040131961905991567 7123088599704664339 5870099558225426712 4720525040998822549 12711505935871952670 17269997132565194688 8184903992374575283 1296966010452360556 11132245162265222105 5870292471870540646 2150502706122955656 7112529323838764688 12145429661335089364 3961780926960101856 3505931902643644392 1624660011204021021 3051223106234525118 15144727260258489480 13182937648631941320 16295124649044141388 390703719697082219 11109840055390634125 2689130411945524325 5480413893429113057 18311684980937926571 4826992348187126788 1782548287590506927 9711096595793750824 7738018852765659311 4400023248455868976 7725351003662151912 3720498595793726818 1211420476228883467 14589821826971685364 16881123044358726489 7408674064906447067 13501674492888774600 16582075541535567689 8347602767497601635 6381934776965647686 10263297979864050943 3215353532173291047 8407102061396424906 5560145068726373290 14733202979112141245 2348284111416277786 12007145240361014200 14321852629802604182 11604032834729670322 3656881154047071660 6380815176777034181 16765961985941642342 14760922942796688847 17961961100859156266 14914760262130656386 16505104648192656800 13551123478636944374 849860458950733748 2829923366053088912 6436725657505378621 8591707907556666762 8668285774437591161 8545279147960154288 16709371074816436007 2001542402795523496 113414878675250447 3429259328697129816 3830697877418312071 3643973932743332514 4762709661401400516 3172092586287153614 4990108021613935461 6309526930826375483 16521886191119375202 15174642434450932981 5992045062446904490 400215806665611643 6856813438443785468 1192388451320695445 13922306477621438415 15385454212400878109 10698484684778287526 2523597794164760121 6226234008721939075 7887633443962264146 7687114431456904119 7539381069019906239 17471808109483787691 3156497795808676127 10786127604304688140 7978910237431216784 6789630067386090870 8475773255592001570 568312154735902907 401827624509745488 17466054829735372505 986492248387148142 17278090280615713237 3170523778423876083 13123041420804423812 4243454053748095788 11055519116385393595 2653505298494796903 12841238462592962315 3059093237421529026 17371985096539676088 16082515753483926918 18251730320383491216 15266401269036586496 18222743510459959119 12041393975721794631 14510490494322009039 10650907769058761178 12913109252546056698 11318403107146927381 11888346870770221083 9321553306422459369 2310997056970652860 34
next_genome_id: 10100
next_species_id: 149
threshold: 6
innovations:
  next_node: 17
  next_innovation: 36
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 13, 28], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 14, 30], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 12, 26], [2, 15, 32], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 11, 24], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 9, 20], [4, 10, 22], [4, 16, 34], [9, 6, 21], [10, 5, 23], [11, 6, 25], [12, 8, 27], [13, 8, 29], [14, 5, 31], [15, 5, 33], [16, 7, 35]]
  splits: [[0, 8, 13], [1, 5, 14], [2, 5, 15], [2, 8, 12], [3, 6, 11], [4, 5, 10], [4, 6, 9], [4, 7, 16]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.83796439046393, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3412417209668624, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2916051820722523, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.117371716273395, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5971130113120836, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.25993640814236973, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4931430368914158, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.353214059745513, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5565492996730232, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0302590421944644, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.49134781856499843, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4417275191829702, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0648862057393838, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.837321773602806, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.375997054463831, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8409631411934326, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.7309044632651407, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4766143808458352, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5159851298208473, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.0519348250391563, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.83796439046393, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5130114042552123, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1048954969885858, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0108496063123524, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.07416078154274597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37193265816298826, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.28468742780177897, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.13510652093997721, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.703338453449354, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.390903614313439, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6315671350875101, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.578665347522534, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6088586640496954, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.216216512923416, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2184722363859941, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.110295561149241, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.7309044632651407, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5632973221628942, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5159851298208473, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.823594149643348, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.83796439046393, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8219711605160844, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9438036038748363, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0108496063123524, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3820003130961802, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07011201300462729, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.28468742780177897, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.353214059745513, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.703338453449354, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8586647876204607, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.524067881284632, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.578665347522534, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.097602644706044, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.216216512923416, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.05925673537157072, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3812578312395234, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.866366403503263, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4766143808458352, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9101382555489239, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9876024799503809, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3626784278316544, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3412417209668624, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2916051820722523, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7624494505174304, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5971130113120836, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0006784909753704965, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.28468742780177897, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.353214059745513, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6961468231108285, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8586647876204607, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2113298235720184, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4417275191829702, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7440547257265433, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.4895468701492534, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2184722363859941, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3812578312395234, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.7309044632651407, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4766143808458352, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5159851298208473, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.0519348250391563, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.83796439046393, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3412417209668624, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2916051820722523, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.117371716273395, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5971130113120836, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3281885657925273, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4931430368914158, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.353214059745513, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5565492996730232, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0302590421944644, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.49134781856499843, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4417275191829702, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0648862057393838, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.01994016875569, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.375997054463831, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8409631411934326, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.7309044632651407, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4766143808458352, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5159851298208473, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2990829118107925, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.183107942940729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8134208275704073, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2916051820722523, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8934177213669063, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.07416078154274597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07011201300462729, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.28468742780177897, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06050616799474284, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.703338453449354, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8586647876204607, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.36587300260223343, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.578665347522534, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0648862057393838, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.216216512923416, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.375997054463831, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8409631411934326, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.7309044632651407, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4766143808458352, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5159851298208473, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.823594149643348, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.83796439046393, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5130114042552123, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4286494929124012, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0108496063123524, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.07416078154274597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07011201300462729, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.28468742780177897, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1382822710043901, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.703338453449354, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8586647876204607, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7684135523758395, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.578665347522534, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.097602644706044, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.216216512923416, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2184722363859941, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3812578312395234, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.0578976883789353, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4766143808458352, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5159851298208473, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8178399262622935, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.83796439046393, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.34745318821753635, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2916051820722523, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0108496063123524, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5903655707901175, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.25993640814236973, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1170240359000832, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.353214059745513, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.914021052132362, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8237632520958973, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7139881316558272, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.578665347522534, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.097602644706044, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.837321773602806, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2184722363859941, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3812578312395234, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.7309044632651407, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.018786156720188185, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5159851298208473, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2870634108801773, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.83796439046393, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3412417209668624, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2916051820722523, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5610325174179516, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8833141041194619, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.25993640814236973, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4931430368914158, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5365584230523802, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5565492996730232, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0302590421944644, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.49134781856499843, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.442805932696139, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0648862057393838, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.447418825377841, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.375997054463831, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8409631411934326, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.7309044632651407, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4766143808458352, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5159851298208473, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.0519348250391563, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.83796439046393, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8872203370386356, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2916051820722523, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.117371716273395, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5971130113120836, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8382416753710683, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4931430368914158, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8426115018744187, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5565492996730232, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0302590421944644, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.713547353950901, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4417275191829702, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9007810667183527, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.837321773602806, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5741927452195348, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8409631411934326, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.7309044632651407, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4766143808458352, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5159851298208473, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5569365619372637, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.83796439046393, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3412417209668624, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4527988246127463, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0108496063123524, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.07416078154274597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.25993640814236973, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4931430368914158, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.353214059745513, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5565492996730232, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8586647876204607, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.49134781856499843, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4164307592697547, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6463662207276526, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.216216512923416, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2184722363859941, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3812578312395234, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.7309044632651407, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4766143808458352, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5159851298208473, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.823594149643348, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6872019739123403, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2229714679479542, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4286494929124012, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0108496063123524, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.07416078154274597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5819600460429488, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.28468742780177897, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.353214059745513, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.703338453449354, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9710875156218154, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.09648022102521844, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.578665347522534, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.097602644706044, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.216216512923416, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2184722363859941, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2620350754485736, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.45851773963618925, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0741433247046612, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5159851298208473, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.823594149643348, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0466740026315933, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6185428039970995, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5138104971612723, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.117371716273395, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5971130113120836, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.25328689677238747, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4931430368914158, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.353214059745513, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5565492996730232, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0302590421944644, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.49134781856499843, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4417275191829702, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8171417592170623, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.837321773602806, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.375997054463831, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.5320409095575878, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.7309044632651407, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6668210518346327, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5159851298208473, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4651709092647924, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6599255864374544, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7810685304341922, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8906000451714238, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9036701519026227, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7016957734051714, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2312022707537635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.440840336935446, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9144902413508351, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.09547332539136305, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.8336815970834657, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.47727721917396204, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0305515688116453, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.117208659151061, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.850437590244511, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.28482446667598926, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9712321317424323, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3349352579878158, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4813585622661809, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8109121870716638, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3062249974941882, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8437972536347417, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7810685304341922, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9728421999597061, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7924126676414747, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7016957734051714, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2312022707537635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.440840336935446, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9144902413508351, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4796657604752533, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.8336815970834657, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.642529538709827, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7482364270235805, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.117208659151061, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.850437590244511, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5699044893210699, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2772122566574777, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3349352579878158, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.16854401561974647, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8109121870716638, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3062249974941882, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.39592149231819673, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.369439539454203, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.016118450196359158, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.201453984112452, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0038172475392666, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.053143489284412, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.203708528829145, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.032704622611895, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.873816828233414, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.36239244087534683, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4806456321123589, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4789926728126196, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.005377589907928471, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.850437590244511, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.28482446667598926, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4337506938077023, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.355148730475737, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1391785618426917, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7533580573380492, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08146916530455836, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.39592149231819673, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.041624589524380085, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1746766152680574, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3030970061273397, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.996312121108465, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3702772714596152, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.203708528829145, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.032704622611895, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5503587214134411, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.36239244087534683, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4806456321123589, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6879669843925997, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.005377589907928471, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.850437590244511, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.28482446667598926, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6319609344823283, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.014697476830458703, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1391785618426917, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8823286344429195, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.25424759646739326, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7899857694343093, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.469320392634555, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.37057522571207513, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9036701519026227, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7016957734051714, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.967198297462036, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.440840336935446, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9144902413508351, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.09547332539136305, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.512871199791863, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.47727721917396204, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0305515688116453, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.117208659151061, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4774896766116596, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.28482446667598926, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8430908562708312, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.08132328920460252, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4813585622661809, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6049722266014312, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3062249974941882, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.09156203686922315, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7810685304341922, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8906000451714238, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3030970061273397, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7016957734051714, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2312022707537635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.440840336935446, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9144902413508351, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.0139825471151111, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.8336815970834657, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0437745935456662, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4789926728126196, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.005377589907928471, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7289087850336824, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.071257040525218, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6319609344823283, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3349352579878158, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4813585622661809, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7533580573380492, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08146916530455836, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.39592149231819673, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.041624589524380085, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1746766152680574, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3030970061273397, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0038172475392666, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3702772714596152, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7162553843603197, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.032704622611895, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5647914121628446, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.02145562888472674, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7636532998665111, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4789926728126196, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.729377909972085, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6775351901931801, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.28482446667598926, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.31576380375148655, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.004806689803510067, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1391785618426917, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.2312062729903976, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08146916530455836, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.39592149231819673, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7810685304341922, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1746766152680574, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0213921348377561, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3956602283632558, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3702772714596152, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.203708528829145, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.579600901612502, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.09547332539136305, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.36239244087534683, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4806456321123589, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.49284252011251106, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5874110945711266, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.850437590244511, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.28482446667598926, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3797250949336737, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.004806689803510067, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.14477846868677002, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7533580573380492, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2987667273165664, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.39592149231819673, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5993260132413762, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6952785072291813, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.866838565893939, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0038172475392666, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3702772714596152, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.217727219960065, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9840806276980594, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9726734193479394, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.36239244087534683, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8247843481369603, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3260014697133393, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.21928357539443205, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.850437590244511, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.28482446667598926, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6319609344823283, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.004806689803510067, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1391785618426917, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.2174338269144402, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08146916530455836, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2445799571424379, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6120710972653121, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2578559447058541, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4573564395557051, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04779843039035492, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.03351517338994349, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3913635314753401, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.805831126902599, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.43308979479570575, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2824799634835728, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.380174374170514, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8922528389134508, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.826708353837496, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2871711567823814, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6524745232623892, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.11951403344089206, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6465625019701644, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.41463489016582805, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4920195101671278, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2801993864903032, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.44950100725673686, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1498851814664429, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2578559447058541, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4573564395557051, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.23254396099881464, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6743833369383927, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3913635314753401, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2430787424125502, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.43308979479570575, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2824799634835728, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.380174374170514, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7673876275305659, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.826708353837496, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2871711567823814, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2755238726373621, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.285768194232754, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2896037883811926, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.41463489016582805, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.565025233781563, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2801993864903032, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.44950100725673686, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1498851814664429, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9141095128787489, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4354605167761749, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.23254396099881464, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3456429690843574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0403063991573158, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2430787424125502, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.20533031417114772, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.35202148100275427, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7612464449918719, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.174316287874398, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.465987869098869, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.101242526933699, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4228108195205489, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1341340710061556, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1371953734336349, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.185402620412193, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.341839997638592, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.37654098332380215, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2445799571424379, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6120710972653121, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2578559447058541, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4573564395557051, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04779843039035492, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10873390277889212, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5943965616660853, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.5272829675968063, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.43308979479570575, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2824799634835728, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.380174374170514, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8922528389134508, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.826708353837496, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2871711567823814, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6524745232623892, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.11951403344089206, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.247275411966867, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6193537786172637, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4920195101671278, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2801993864903032, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.44950100725673686, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1498851814664429, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7192970098526229, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4354605167761749, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.35025262975687427, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3456429690843574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3913635314753401, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2430787424125502, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5637312069617433, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.043271208971371156, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4470555572008955, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.479051258414567, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9801198177912378, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.627841495529182, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4228108195205489, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1341340710061556, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.45332190679914264, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07644819789698798, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6354528423285988, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3585179075552665, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.44950100725673686, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1498851814664429, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5459088642075113, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.28649839738322164, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.23254396099881464, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3456429690843574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3913635314753401, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6500733875016231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.20533031417114772, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.26629283369472334, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.933256379651227, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.174316287874398, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5025072001644884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.627841495529182, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4228108195205489, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1341340710061556, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2896037883811926, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07644819789698798, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4563296194802347, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3585179075552665, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9633189392335586, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6120710972653121, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10671325347654004, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4573564395557051, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04779843039035492, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3323617670367583, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3913635314753401, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.805831126902599, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.379006166274632, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2824799634835728, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.380174374170514, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8922528389134508, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.826708353837496, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2871711567823814, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6524745232623892, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.11951403344089206, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6465625019701644, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.41463489016582805, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4920195101671278, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2801993864903032, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.06963215114355892, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1498851814664429, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9880984101658752, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4354605167761749, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.23254396099881464, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3456429690843574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3913635314753401, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2430787424125502, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.20533031417114772, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4665711865036553, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.30676408467247307, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.174316287874398, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5025072001644884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9640011058308477, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4228108195205489, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1341340710061556, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.23902781884057855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07644819789698798, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.23781357573731993, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3585179075552665, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.44950100725673686, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1498851814664429, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5459088642075113, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4354605167761749, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.23254396099881464, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3456429690843574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4045380210448174, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2430787424125502, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0971106061378326, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.26629283369472334, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4470555572008955, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2408729168967665, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5025072001644884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.627841495529182, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4228108195205489, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1341340710061556, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2896037883811926, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07644819789698798, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.341839997638592, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3585179075552665, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7727492038332553, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.021061198606313614, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5235462370053588, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3644381690111462, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7216923284298284, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4036774680724013, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5578704829832526, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9725782521888361, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6172460725846123, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4083941601987457, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.24979068275681438, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7287070927640469, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7319974687964226, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6976100415737214, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.34391264854400605, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.2494599930649826, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5672491402865603, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.782948783354725, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3758925516717881, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5374725021837414, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35595148456047665, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.18063576301860254, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5235462370053588, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1390802129622548, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.14822927253759732, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4036774680724013, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5578704829832526, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9725782521888361, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6172460725846123, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.749172568272896, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.13582985753953009, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.20169912862484424, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7319974687964226, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6976100415737214, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.13291256722975114, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.823330040969266, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.43079686875751627, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.5556262901976114, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2540045261928785, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5374725021837414, enabled: true}
  - id: 10033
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
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.08872820089614103, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.021061198606313614, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4716029925245446, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1390802129622548, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7216923284298284, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4036774680724013, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5578704829832526, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9725782521888361, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9694915180999611, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.749172568272896, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.24979068275681438, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.20169912862484424, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7319974687964226, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6976100415737214, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5579625165454181, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.823330040969266, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.531842214865913, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3906941234612438, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2540045261928785, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5374725021837414, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35595148456047665, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.021061198606313614, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5235462370053588, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1390802129622548, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.10394231608280147, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4036774680724013, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5578704829832526, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9725782521888361, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6172460725846123, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.749172568272896, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.24979068275681438, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.07490971893993212, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7319974687964226, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6976100415737214, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.11388077038411099, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.823330040969266, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.40311812137860636, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.392079871028906, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2540045261928785, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5374725021837414, enabled: true}
  - id: 10035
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
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.19415105182607273, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.021061198606313614, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5235462370053588, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1390802129622548, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7216923284298284, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8742985672722416, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5578704829832526, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.855268376538391, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.49079290734615266, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.749172568272896, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.24979068275681438, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.42206321349828424, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7319974687964226, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6976100415737214, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.005975324647140123, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.823330040969266, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.531842214865913, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3906941234612438, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3107276883503327, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5374725021837414, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3737636905443319, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3487364554715446, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10006869100741661, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2288754867914846, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5488825877861059, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.047231136357068326, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8654637214994728, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07900385292948098, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08755135620103571, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2493349480100628, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2895667158060213, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09055073026669747, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.35257934988729933, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.618873731707653, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9168943051528541, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7664668905359988, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2351328233002028, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.18149027136757828, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1736574585561133, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5720659004411097, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3737636905443319, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.438845361950961, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4448225440331361, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3406145642608558, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5488825877861059, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08374550507268616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8654637214994728, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07900385292948098, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08755135620103571, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2493349480100628, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.9647988896927537, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09055073026669747, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.35257934988729933, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.618873731707653, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9168943051528541, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8397849493567076, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2351328233002028, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.041418623382390524, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1736574585561133, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5720659004411097, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3737636905443319, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.17324064206063894, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10006869100741661, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8677542476408512, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6231655863437511, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8785233786743476, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8654637214994728, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1456736535567241, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8505099802543719, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2493349480100628, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2895667158060213, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.416665858598009, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.42408611604225177, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.618873731707653, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9168943051528541, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7665584060737942, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2351328233002028, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.411981356850877, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1736574585561133, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3170575230133059, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3737636905443319, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3487364554715446, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.09951357721941073, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.446361614546305, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5488825877861059, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.047231136357068326, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8654637214994728, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.047827551048204145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08755135620103571, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7642526332451092, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2895667158060213, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.416665858598009, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.35257934988729933, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.07265876045759, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9168943051528541, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7664668905359988, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2351328233002028, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.18149027136757828, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7583245982947957, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5720659004411097, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.26283266657193816, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3487364554715446, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2669105686796769, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9963209219221567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5173004011141371, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06140016072059687, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.253578047659707, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.021586492603880597, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5431083482230649, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6293178541807514, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2895667158060213, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09055073026669747, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.35257934988729933, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2775892919737952, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.448939343759363, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7664668905359988, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2351328233002028, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.16494145600114668, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5445214634325426, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3684288838950409, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3737636905443319, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3487364554715446, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10006869100741661, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.168799731780425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5488825877861059, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.047231136357068326, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5873401712704243, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.14010151337050297, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5431083482230649, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6293178541807514, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2895667158060213, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09055073026669747, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.35257934988729933, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2319256195162247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.629791394526134, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7483692661962151, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0119230805357187, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.18149027136757828, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1736574585561133, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5720659004411097, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3737636905443319, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3487364554715446, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.11217640597933692, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2288754867914846, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5173004011141371, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06140016072059687, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5873401712704243, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.13925012623302854, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5431083482230649, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6293178541807514, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3736750016732189, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09055073026669747, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.35257934988729933, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.618873731707653, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.629791394526134, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7664668905359988, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4998939037242522, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.16494145600114668, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1736574585561133, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.19271584451734688, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.08739902010150391, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.198623346358183, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10006869100741661, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2288754867914846, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5488825877861059, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.047231136357068326, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8654637214994728, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07900385292948098, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08755135620103571, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0929114011254282, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5113835212701554, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09055073026669747, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.35257934988729933, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.618873731707653, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9168943051528541, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0205438663280622, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2351328233002028, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.18149027136757828, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1736574585561133, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5720659004411097, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3737636905443319, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3487364554715446, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10006869100741661, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2288754867914846, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1789080970306114, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.047231136357068326, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7488998465138826, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07900385292948098, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08755135620103571, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2493349480100628, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2895667158060213, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9275453390342483, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.22421541059928807, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.21323292342952738, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9168943051528541, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7664668905359988, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2351328233002028, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.18149027136757828, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1736574585561133, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5720659004411097, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3737636905443319, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.17324064206063894, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.207664299067411, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5788354531673687, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6231655863437511, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8785233786743476, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8654637214994728, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.09695712145565474, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.10686515815030567, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2493349480100628, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2895667158060213, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.416665858598009, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.42408611604225177, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.618873731707653, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9168943051528541, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3948612792772563, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2351328233002028, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.29025486093754116, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1736574585561133, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3170575230133059, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4188362646310515, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7810685304341922, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3378176264190234, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1810080668292406, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1927897605972873, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1141568645998214, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.440840336935446, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.643305632726962, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0432351321624564, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.3830055653250897, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2314628537914812, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.746943941315811, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.543492251981637, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.6382972481439757, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.16164380827155672, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.07571938832005509, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.06642594180050876, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.24652748802511815, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6214859597398443, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3062249974941882, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2497759064431642, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6375574397591346, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3378176264190234, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1810080668292406, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1927897605972873, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1141568645998214, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.440840336935446, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.597841194584064, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0432351321624564, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.093708112193734, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2314628537914812, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.746943941315811, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.543492251981637, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.6382972481439757, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.16164380827155672, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.07571938832005509, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.06642594180050876, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.24652748802511815, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.42182790554753535, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3644348863863254, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4188362646310515, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7810685304341922, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3378176264190234, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.531872675246988, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1927897605972873, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1141568645998214, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.440840336935446, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.643305632726962, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9088572928862712, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.3830055653250897, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.064088909996077, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.746943941315811, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9991715463270758, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.6382972481439757, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.16164380827155672, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1247754340671277, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.06642594180050876, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.16889147976705304, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6214859597398443, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7357046752705403, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4188362646310515, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.34051545511433234, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3023471752402538, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1810080668292406, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1927897605972873, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8920356021726639, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.440840336935446, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.6744557861376634, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0432351321624564, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.059218082564386, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.47727721917396204, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0305515688116453, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2912773950069605, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.6382972481439757, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.16164380827155672, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.07571938832005509, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.06642594180050876, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.24652748802511815, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.496037934285358, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3062249974941882, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4188362646310515, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5128638457227257, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3023471752402538, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1810080668292406, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.720015050317859, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8920356021726639, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.440840336935446, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8551231086843887, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5933897130337622, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.059218082564386, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.47727721917396204, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0305515688116453, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.262747594815129, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.6382972481439757, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.16164380827155672, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.07571938832005509, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5806287224922462, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.922211289451692, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.496037934285358, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3062249974941882, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4188362646310515, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5128638457227257, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3023471752402538, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1810080668292406, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2662482233135792, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8669241947675852, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.440840336935446, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.643305632726962, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0432351321624564, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.5234175803763006, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.47727721917396204, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.746943941315811, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2912773950069605, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.49535384555729, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.16164380827155672, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.07571938832005509, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.06642594180050876, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.922211289451692, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6214859597398443, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3062249974941882, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.107521973664408, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7810685304341922, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3378176264190234, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8537434413296088, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8444549723661294, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1141568645998214, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.440840336935446, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7635910132473585, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0432351321624564, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.819885978802884, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1571690864543693, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.746943941315811, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.543492251981637, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.6382972481439757, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.67469252325422, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.07571938832005509, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.06642594180050876, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.24652748802511815, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6214859597398443, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3062249974941882, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4188362646310515, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5128638457227257, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.008492783369700385, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.2649724139561864, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7792562295748913, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.40045211374482537, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.440840336935446, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.643305632726962, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0432351321624564, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.590005619574923, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.47727721917396204, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.7606623242885804, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2912773950069605, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.6382972481439757, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.16164380827155672, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.05190118169607248, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.06642594180050876, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.24652748802511815, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.496037934285358, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3062249974941882, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4188362646310515, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7810685304341922, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3023471752402538, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1810080668292406, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7180246173935452, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8920356021726639, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.440840336935446, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.643305632726962, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0432351321624564, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.059218082564386, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2314628537914812, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0305515688116453, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.543492251981637, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.6382972481439757, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.16164380827155672, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.07571938832005509, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5806287224922462, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.24652748802511815, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6214859597398443, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3062249974941882, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4188362646310515, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7810685304341922, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3378176264190234, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1810080668292406, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1927897605972873, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1141568645998214, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.945421846135514, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.631060894420881, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1661091916345694, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.3830055653250897, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09196459419910674, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.47694869426301734, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2912773950069605, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.6382972481439757, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.16164380827155672, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.07571938832005509, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4583240540334152, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8516343432378102, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7036780531712723, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3062249974941882, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4188362646310515, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5128638457227257, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3123367025223023, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1810080668292406, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7180246173935452, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8920356021726639, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.284981424937645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.643305632726962, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1661091916345694, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.059218082564386, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.47727721917396204, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0305515688116453, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2568849540701708, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6735572470763795, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.16164380827155672, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.07571938832005509, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5806287224922462, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4356549067364177, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5919127781687075, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3062249974941882, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4188362646310515, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7217861195232805, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.41945342641400774, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1810080668292406, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3095331102383054, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2728259368390099, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.440840336935446, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.94797048641511, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.10214709811885292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.3830055653250897, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5958244773009899, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0305515688116453, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4081644973446563, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.6382972481439757, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.16164380827155672, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.38686093655109405, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5806287224922462, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4091828438099988, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6214859597398443, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3062249974941882, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4188362646310515, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5128638457227257, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3023471752402538, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1810080668292406, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7180246173935452, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8920356021726639, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.440840336935446, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.643305632726962, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.10850643780611513, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.059218082564386, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0336203517661922, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0305515688116453, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.5259690729176603, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.6382972481439757, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5842007748114804, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5844661655596433, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5806287224922462, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1580037807275836, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.496037934285358, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3062249974941882, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4188362646310515, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7810685304341922, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3023471752402538, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1810080668292406, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7180246173935452, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1141568645998214, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.440840336935446, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.643305632726962, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6862732573139485, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.3830055653250897, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2314628537914812, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4912409052973423, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.543492251981637, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.6382972481439757, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.16164380827155672, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.07571938832005509, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.06642594180050876, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.24652748802511815, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.496037934285358, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3062249974941882, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.936141309153723, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2654755520730931, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.19125340177861, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3899123244874463, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3276333700864111, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07240446639476031, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.98177652677925, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1731505719524742, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6619136421270775, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6246795105122855, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6054193052761453, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0479977918105594, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.04789244151943961, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4873995991254019, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8498392385499258, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6793854160817289, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.10846189811476603, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4416907180557638, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5555294065541144, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2689931672602095, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5262345064730605, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2654755520730931, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7477285593557286, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7447691790144284, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3276333700864111, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.40485880692632836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4964699208430461, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.17499699858803686, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.522704280887392, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8223816447179155, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2800048418136687, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7953646083586032, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.029434238614823, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5169719578982093, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.418371829141606, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3413815484633702, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6147220466668487, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46679463591118364, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.26674344474680317, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2689931672602095, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5262345064730605, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2654755520730931, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0949625008729154, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4083884853886686, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3276333700864111, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07240446639476031, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.98177652677925, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.17499699858803686, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6324651241706294, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9618990842189393, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6054193052761453, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2676035823190648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.826708353837496, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.31386817834409786, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.418371829141606, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6793854160817289, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6147220466668487, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.35787339450635924, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5555294065541144, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.31749350632945855, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5262345064730605, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2654755520730931, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2635140557542641, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4083884853886686, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3276333700864111, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07240446639476031, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.98177652677925, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.19953027647315386, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6587764928408328, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9618990842189393, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6054193052761453, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0479977918105594, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3120507480904766, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4873995991254019, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.418371829141606, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6793854160817289, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9731655470579177, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5219534761323678, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6335808875943957, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0265179820711396, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7255756826298443, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2654755520730931, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4569647140259461, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4083884853886686, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.081607772307784, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07240446639476031, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.7763460640619835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.17499699858803686, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2657659231541403, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9618990842189393, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6054193052761453, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0479977918105594, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1993613676480988, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4873995991254019, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.418371829141606, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6793854160817289, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6147220466668487, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46679463591118364, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5555294065541144, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2689931672602095, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5262345064730605, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2654755520730931, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4461210995017013, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4083884853886686, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3276333700864111, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07240446639476031, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.166208556980625, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.17499699858803686, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.501208869944932, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9618990842189393, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6054193052761453, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0479977918105594, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.826708353837496, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4873995991254019, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.418371829141606, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6793854160817289, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6147220466668487, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46679463591118364, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5555294065541144, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0397469697111479, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.32135357210123955, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4175623023902484, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6174137238024935, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.028822220425519296, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7216923284298284, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4036774680724013, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12807875981089722, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.21317259520689325, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.41057816535144376, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.046462159717072, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.18432113086732116, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.30052020315088185, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7319974687964226, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9392865560015351, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.210217734993274, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2014393386838258, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.026452321434371373, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4760370125851225, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3757640014066452, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6204359790634937, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3173977228563259, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4175623023902484, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6174137238024935, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.028822220425519296, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7216923284298284, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4036774680724013, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04934866880589009, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.21317259520689325, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.41057816535144376, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.046462159717072, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.500559609916374, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.30052020315088185, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7319974687964226, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3679898789803224, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4648942707091064, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2014393386838258, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.026452321434371373, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4760370125851225, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3757640014066452, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5979459896207402, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.41599347566580847, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.39488033203889444, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.43817423623718504, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.028822220425519296, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7216923284298284, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1783466516254468, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8611405952763617, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1820782579490061, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1220627277583792, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5535152600469018, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.18432113086732116, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.30052020315088185, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6595707054759522, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.033322035551702, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7643957300215577, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2014393386838258, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.17899736070270653, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.08171403495116869, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9237274804942956, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4319006131223642, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.41599347566580847, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4175623023902484, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6174137238024935, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.028822220425519296, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8600783420435448, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9094821817941248, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12807875981089722, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1820782579490061, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.41057816535144376, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.046462159717072, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.18432113086732116, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.30052020315088185, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7319974687964226, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9392865560015351, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7643957300215577, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2014393386838258, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.026452321434371373, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.6287686524082075, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1636968391321454, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6204359790634937, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.293896165103347, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7810685304341922, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3378176264190234, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1810080668292406, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1927897605972873, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.1769381174148648, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.308963714354199, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6583619082739274, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0432351321624564, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.403435603632113, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2314628537914812, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.746943941315811, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.543492251981637, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.027752118208917, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.16164380827155672, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.07571938832005509, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7822126029538218, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4450548724256056, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6214859597398443, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0640986179156948, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.293896165103347, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.41095475899724, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7893539437779185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1810080668292406, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3410749137045277, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.1769381174148648, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.231260369306881, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.886886994479139, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4842961655214282, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.403435603632113, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2314628537914812, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.746943941315811, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.543492251981637, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.7591081392480263, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3900746388882195, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7043471632310269, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7822126029538218, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4450548724256056, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6214859597398443, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8953034117730185, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3481146037422413, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7117618464695155, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3378176264190234, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.453884153158421, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.765105273895884, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.1708177626486926, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.308963714354199, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6583619082739274, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0432351321624564, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.403435603632113, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.18780583600945164, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.746943941315811, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6259912986872405, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.943028111678701, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.16164380827155672, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.07571938832005509, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7822126029538218, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.41894857165798804, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6214859597398443, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.28717355337596107, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8928028483991889, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06455676737869709, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3378176264190234, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1810080668292406, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.27947266281748, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.677313194767593, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.308963714354199, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6583619082739274, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0432351321624564, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.403435603632113, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2314628537914812, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.746943941315811, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.543492251981637, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.943028111678701, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7752882664888563, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.07571938832005509, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7822126029538218, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4450548724256056, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17577529064295627, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0640986179156948, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.293896165103347, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7810685304341922, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3378176264190234, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1810080668292406, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7282214309201573, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.1769381174148648, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.308963714354199, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6583619082739274, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0432351321624564, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.403435603632113, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2314628537914812, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.746943941315811, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.543492251981637, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.027752118208917, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.16164380827155672, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.07571938832005509, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.31200929930193483, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4450548724256056, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.872581823175189, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0640986179156948, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3481146037422413, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7810685304341922, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.492555195662574, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.3640407500794867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.765105273895884, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.1282825239211243, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.4412856616231515, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1782029584896225, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8764401888956335, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.033590521374145, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.18780583600945164, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.746943941315811, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.543492251981637, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.943028111678701, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8618424864027143, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.07571938832005509, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7822126029538218, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4148113725661592, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.43183906194983646, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3062249974941882, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3481146037422413, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9592513048924112, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3378176264190234, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.894228637737985, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1927897605972873, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.952095636960273, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.669107700352647, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1782029584896225, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6487429122218402, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.434386492455858, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2314628537914812, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.587229996463081, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.4237702229048423, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.943028111678701, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.36479506341026263, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.07571938832005509, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7822126029538218, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4450548724256056, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.34654197343834936, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6225107511319574, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.293896165103347, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7810685304341922, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6873699065441465, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1810080668292406, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1927897605972873, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.880530509016216, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.538384556875821, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9263355475683764, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0432351321624564, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.403435603632113, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2314628537914812, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.746943941315811, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.543492251981637, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.027752118208917, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.16164380827155672, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.07571938832005509, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7822126029538218, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4450548724256056, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6214859597398443, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0640986179156948, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.706314730657704, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7810685304341922, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3378176264190234, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1810080668292406, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.765105273895884, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.807153539379698, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.4412856616231515, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5087138136968716, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0432351321624564, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.9300891502485737, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.18780583600945164, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.999172168108312, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.543492251981637, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.943028111678701, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.16164380827155672, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.07571938832005509, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7822126029538218, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9053339078331049, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6292848141009293, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3062249974941882, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.743186768052134, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.813252846330332, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3378176264190234, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1810080668292406, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.765105273895884, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.952095636960273, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.278654021567798, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9251047334057518, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8764401888956335, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.509758619760151, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.18780583600945164, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.746943941315811, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7584542397560232, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.943028111678701, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.16164380827155672, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.07571938832005509, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7822126029538218, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3888433760374882, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.34654197343834936, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4908708680895628, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3481146037422413, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.362178547187885, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3378176264190234, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1810080668292406, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1927897605972873, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.260116520438958, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.308963714354199, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1845636224865883, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0432351321624564, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.3830055653250897, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2314628537914812, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.746943941315811, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.543492251981637, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.943028111678701, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.16164380827155672, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.07571938832005509, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7822126029538218, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4450548724256056, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8699383246160952, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.8920767196763997, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6685160159178325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.31395740993025184, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4227207320122115, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.325300041167474, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8963708923466858, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2312022707537635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2964927340299717, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12648105858332648, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0432351321624564, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.853710674384997, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.47727721917396204, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.240338824298219, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2912773950069605, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.5482537656617748, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1736405440270195, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.306317084783843, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2835100588913665, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8352066866782047, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.150915003083785, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.40132787189126384, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11442860553914325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0262425593447309, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4227207320122115, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7753571454121885, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.214523707148242, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2677513280169717, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2964927340299717, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12648105858332648, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1817735302515688, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.853710674384997, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8586783337139192, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.070121835402221, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2912773950069605, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.5482537656617748, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.652801883386501, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.306317084783843, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5793734164461934, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7519518586798101, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.150915003083785, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.27361874221131566, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7263123872466499, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.31395740993025184, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.654865149521572, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9036701519026227, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8963708923466858, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2312022707537635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2964927340299717, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12648105858332648, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5919371418863304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.853710674384997, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5004325971442439, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.240338824298219, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.9776831285976844, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.561711418826218, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1736405440270195, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.306317084783843, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.024361728175116948, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.05317637039994949, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.281466466754685, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8684707632000142, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6685160159178325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.31395740993025184, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4227207320122115, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.325300041167474, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8963708923466858, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8643067728335916, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2964927340299717, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12648105858332648, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6570235012189563, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.853710674384997, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.36601519468927923, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.3900475542106374, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2912773950069605, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.5482537656617748, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1736405440270195, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.306317084783843, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2835100588913665, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5981094925889912, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.462344797025515, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.362475550784518, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6685160159178325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.44950103854475126, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.289110603143519, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9036701519026227, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8963708923466858, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2312022707537635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.5680534059928255, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12648105858332648, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0432351321624564, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.025810515448706, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.36601519468927923, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.2362117922475404, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.719132440067529, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9662675127570872, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1736405440270195, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6864996101352764, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6734162299282918, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8352066866782047, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.2245343549095207, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.40132787189126384, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6685160159178325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.31395740993025184, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4227207320122115, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.25057070513738045, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.917211865482266, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2312022707537635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2964927340299717, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12648105858332648, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0432351321624564, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.853710674384997, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1829321624332675, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.240338824298219, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2912773950069605, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.5482537656617748, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3615729361985778, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.07229763799590438, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2835100588913665, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7776591143595262, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.150915003083785, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8358670414610314, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5481574011093857, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.31395740993025184, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4227207320122115, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9036701519026227, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8963708923466858, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2312022707537635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2964927340299717, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.34410382997646005, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0432351321624564, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.830483738826763, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.36601519468927923, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.240338824298219, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.9776831285976844, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5098165230304075, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5616236473429507, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1887627480690741, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.024361728175116948, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8352066866782047, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.2245343549095207, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2785375814928674, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5872703667562508, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8019265993601288, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8743690759058247, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3460185439296972, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6770351720399509, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6425847063934236, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5487404908536522, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3759187834103177, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6811930563311874, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.749172568272896, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.06361844359604804, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.0459093508350657, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7319974687964226, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5589922230701375, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9000901594762876, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.1510607250998826, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7908927044414794, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.37656010935731465, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2540045261928785, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5374725021837414, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8110604713139561, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8019265993601288, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8743690759058247, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3460185439296972, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6770351720399509, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6425847063934236, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.12571535330454842, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3759187834103177, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6811930563311874, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.155836804240221, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.24979068275681438, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3547062473484507, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3798812086789018, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.18519108462282202, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9000901594762876, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.1510607250998826, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7908927044414794, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6184278010722917, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2540045261928785, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1988910275546033, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5477578011928979, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8019265993601288, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8743690759058247, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3460185439296972, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6770351720399509, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6425847063934236, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.12571535330454842, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3759187834103177, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6811930563311874, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.749172568272896, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.24979068275681438, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3547062473484507, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0052036451939084, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.32849992234551906, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.103374916659759, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.1510607250998826, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5841081961792304, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6184278010722917, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2540045261928785, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5374725021837414, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3240471612347204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9542710674025036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6950743696890358, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3460185439296972, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6770351720399509, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6071084594788998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.12571535330454842, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.3176968114400354, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6811930563311874, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.749172568272896, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1697425598145481, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3547062473484507, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7319974687964226, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2995134938443096, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9000901594762876, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.1510607250998826, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.30203735306278, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6184278010722917, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4156678468443236, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5374725021837414, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8110604713139561, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8019265993601288, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8743690759058247, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3460185439296972, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6770351720399509, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6425847063934236, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.12571535330454842, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3759187834103177, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8154871403568702, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.749172568272896, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5592135450197632, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3547062473484507, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7319974687964226, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2007293573017852, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9000901594762876, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.1510607250998826, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7908927044414794, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6184278010722917, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2540045261928785, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5374725021837414, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8110604713139561, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8019265993601288, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4173424909828864, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3460185439296972, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6770351720399509, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.483612805021687, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.12571535330454842, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5519790631384591, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3645998447924953, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24028365969292276, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.24979068275681438, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3547062473484507, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7319974687964226, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.14828058614777617, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9000901594762876, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.920171507144159, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7908927044414794, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6184278010722917, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5867637048476786, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.33381069993179424, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.974386607712099, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08103556409915469, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03386359505095937, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.270237402010644, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.37746852385569096, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.27173364968892155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1124056682528636, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7738574697840614, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.33587055577060976, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4560817975019558, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.021202527686986272, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.5461299425431254, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0537597725367478, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7081392121325245, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9728278740766116, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0722774042043028, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.3244199595709327, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.32290461211250204, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.34827768490189537, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.10989817548606312, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1974982536514052, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.23725529715680416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.03233753384215918, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.270237402010644, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.37746852385569096, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.27173364968892155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1124056682528636, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7738574697840614, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2489101204054118, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.26832337906891035, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6054193052761453, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.5461299425431254, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2490014811552397, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7081392121325245, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6197121597294335, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8923689648640633, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.2665306281882365, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.32290461211250204, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.34827768490189537, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.10989817548606312, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1974982536514052, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5726600208367374, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03386359505095937, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.270237402010644, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4704095176831904, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6232842549678002, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1124056682528636, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9478254487914677, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2489101204054118, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9255021210517548, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6054193052761453, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.5461299425431254, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0537597725367478, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7081392121325245, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.09243839834203138, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8923689648640633, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.2665306281882365, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.32290461211250204, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.34827768490189537, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.10989817548606312, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1974982536514052, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.23725529715680416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03386359505095937, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5071471084786245, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.37746852385569096, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9611846822499391, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1124056682528636, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0861774658257077, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.33875397584810973, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4560817975019558, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6054193052761453, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.5461299425431254, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0537597725367478, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7081392121325245, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6197121597294335, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.15785110789906331, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.2665306281882365, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.32290461211250204, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7804262303673742, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.10989817548606312, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1974982536514052, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.23725529715680416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0734548553393175, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.270237402010644, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.37746852385569096, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.27173364968892155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1124056682528636, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7738574697840614, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2489101204054118, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0229301003517524, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4614783437670855, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.5461299425431254, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0537597725367478, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7081392121325245, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.357251826442221, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.829966297872722, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.2665306281882365, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.08651430371747151, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.34827768490189537, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.10989817548606312, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1974982536514052, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.23725529715680416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03386359505095937, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.270237402010644, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.37746852385569096, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.27173364968892155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1124056682528636, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7738574697840614, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2489101204054118, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4560817975019558, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6054193052761453, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.5461299425431254, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0537597725367478, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7081392121325245, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6197121597294335, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.93675027703936, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.2665306281882365, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.32290461211250204, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.34827768490189537, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.10989817548606312, enabled: true}
species:
  - id: 9
    best_fitness: 10
    last_improved: 58
    created: 5
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012]
    representative:
      id: 9905
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.83796439046393, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.5130114042552123, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.4032540424039877, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.117371716273395, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.46583825661434797, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.6480338646028045, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.1651032456342931, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.353214059745513, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.561594414076845, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.2930492217017753, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.8817515027897243, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.7027896322896001, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 2.1781231282333815, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -3.216216512923416, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.375997054463831, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.2846153736114165, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.666001006335608, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.9485169038850506, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.7241431074370073, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.3187844251014704, enabled: true}
  - id: 110
    best_fitness: 4.007278460081395
    last_improved: 85
    created: 68
    members: [10013, 10015, 10016, 10017, 10020, 10021]
    representative:
      id: 9915
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.6599255864374544, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.041624589524380085, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.06769869491460012, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.03219317071337999, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.7016957734051714, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.7235273374664912, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -4.742519719523456, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.9448751233582535, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.0442306796838137, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.0199502954845092, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.9730680844269612, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.6625262177730193, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.0152437620905927, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.132998763152109, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.25269225119508404, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.7460396470263321, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.2426366062174164, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.4813585622661809, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.8109121870716638, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.07789937376053047, enabled: true}
  - id: 121
    best_fitness: 3.256111830994128
    last_improved: 91
    created: 79
    members: [10022, 10023, 10025, 10026, 10028, 10029, 10036, 10038, 10041, 10042, 10043, 10044, 10045]
    representative:
      id: 9923
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.12903039583089157, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.6120710972653121, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.2578559447058541, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.4573564395557051, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.5911110497359132, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.03351517338994349, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.3913635314753401, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.94252457543701, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.43308979479570575, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.2824799634835728, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.380174374170514, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.8922528389134508, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.7553663039725873, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.2871711567823814, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.6524745232623892, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.3420564206099457, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.14416063357304887, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.41463489016582805, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.681827039682463, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.2801993864903032, enabled: true}
  - id: 127
    best_fitness: 4.48723546963455
    last_improved: 93
    created: 84
    members: [10031, 10032, 10033, 10034, 10035, 10066, 10067, 10068, 10069]
    representative:
      id: 9969
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: gaussian}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.7845252450385669, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.31383666190296416, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.5220077607412548, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.028822220425519296, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.5891029054551722, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.1096197428928385, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.12807875981089722, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.9287041044052377, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.0786422066639203, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.046462159717072, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.9754954158715715, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.30052020315088185, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.8904162374354715, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.8501916497796671, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.2847048325178224, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.7763586247621385, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.237953497347607, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.4760370125851225, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.4278289022015849, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.01128135113166, enabled: true}
  - id: 133
    best_fitness: 8.437959722917153
    last_improved: 94
    created: 89
    members: [10037, 10039, 10040]
    representative:
      id: 9939
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.3737636905443319, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.3487364554715446, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.10006869100741661, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.7507040860382116, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.2587563794007393, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.047231136357068326, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.8654637214994728, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.07900385292948098, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.04328091887449134, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.2493349480100628, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.2895667158060213, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.09055073026669747, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.35257934988729933, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.9774709650757901, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.8401757625558588, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -2.1878790993680326, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.2351328233002028, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.18149027136757828, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.3908600168802339, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.5720659004411097, enabled: true}
  - id: 137
    best_fitness: 4.007278460081395
    last_improved: 96
    created: 95
    members: [10014, 10018, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10082]
    representative:
      id: 9954
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.4188362646310515, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.9944738813714835, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.0972026475013508, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.1810080668292406, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.7180246173935452, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.2312022707537635, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -4.440840336935446, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.942802850631338, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.5447801567838841, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 4.059218082564386, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.47727721917396204, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.0305515688116453, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 2.2912773950069605, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.6382972481439757, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.27429669206417756, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.07571938832005509, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.5806287224922462, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.6904050517816802, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.5897464888456836, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.8253960253512056, enabled: true}
  - id: 139
    best_fitness: 1.2725990378272343
    last_improved: 98
    created: 96
    members: [10060, 10061, 10062, 10063, 10064, 10065, 10095]
    representative:
      id: 9956
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.5262345064730605, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.23725529715680416, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.2635140557542641, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.0560040175040641, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.7513747442453234, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.07240446639476031, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.98177652677925, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.26012803814088187, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.5386132605496045, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.608021039275238, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.6054193052761453, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.0479977918105594, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.826708353837496, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.4873995991254019, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.418371829141606, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.2852519776562685, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.6147220466668487, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.32290461211250204, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.6908213230382065, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.20939154067202798, enabled: true}
  - id: 143
    best_fitness: 1.6898265817498626
    last_improved: 98
    created: 98
    members: [10081, 10083, 10084, 10085, 10086, 10087]
    representative:
      id: 9980
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.6685160159178325, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.31395740993025184, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.4227207320122115, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.0704212087977263, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.8963708923466858, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.2312022707537635, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -3.2964927340299717, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.12648105858332648, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.0432351321624564, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 3.853710674384997, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.47727721917396204, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.8318126339907703, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 2.636235999574659, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.5482537656617748, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.1736405440270195, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.306317084783843, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.2835100588913665, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.8352066866782047, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.150915003083785, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.40132787189126384, enabled: true}
  - id: 144
    best_fitness: 1.0318980397658384
    last_improved: 99
    created: 99
    members: [10089, 10090, 10092, 10093]
    representative:
      id: 9931
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.5962635144221698, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.8019265993601288, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.6446106064063721, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.0195909021723075, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.02076854380495441, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.0299051340911962, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.12571535330454842, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.29217683559027696, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.4308357466062946, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.671577705941014, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.36949143968878106, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.3547062473484507, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.06279383536099026, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.8959426976321399, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.5601727960305776, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -4.1510607250998826, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.7908927044414794, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.6184278010722917, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.524959724326592, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.5374725021837414, enabled: true}
  - id: 145
    best_fitness: 0.5964196712543225
    last_improved: 99
    created: 99
    members: [10094, 10096, 10097, 10098, 10099]
    representative:
      id: 9958
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.5262345064730605, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.23725529715680416, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.37073226285077554, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.4083884853886686, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.37746852385569096, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.152808796427228, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.4745489739394513, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.17499699858803686, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.8849181811136715, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.608021039275238, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.6054193052761453, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.0479977918105594, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.5030765345070529, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.4873995991254019, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.6197121597294335, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.743409493566856, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.8405981202464619, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.03402654780097225, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.34827768490189537, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.5810606257118668, enabled: true}
  - id: 146
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10019]
    representative:
      id: 10019
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.39592149231819673, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.041624589524380085, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.1746766152680574, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.3030970061273397, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.0038172475392666, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.3702772714596152, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.7162553843603197, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.032704622611895, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.5647914121628446, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.02145562888472674, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.7636532998665111, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.4789926728126196, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.729377909972085, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.6775351901931801, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.28482446667598926, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.31576380375148655, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.004806689803510067, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.1391785618426917, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.2312062729903976, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.08146916530455836, enabled: true}
  - id: 147
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10024, 10027, 10030]
    representative:
      id: 10024
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.44950100725673686, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.1498851814664429, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.9141095128787489, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.4354605167761749, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.23254396099881464, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.3456429690843574, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.0403063991573158, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.2430787424125502, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.20533031417114772, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.35202148100275427, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.7612464449918719, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.174316287874398, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.465987869098869, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.101242526933699, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.4228108195205489, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.1341340710061556, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.1371953734336349, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.185402620412193, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.341839997638592, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.37654098332380215, enabled: true}
  - id: 148
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10088, 10091]
    representative:
      id: 10088
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.5872703667562508, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.8019265993601288, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.8743690759058247, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.3460185439296972, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.6770351720399509, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.6425847063934236, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.5487404908536522, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.3759187834103177, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.6811930563311874, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.749172568272896, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.06361844359604804, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.0459093508350657, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.7319974687964226, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.5589922230701375, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.9000901594762876, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -4.1510607250998826, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.7908927044414794, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.37656010935731465, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.2540045261928785, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.5374725021837414, enabled: true}
champion:
  fitness: 10
  generation: 18
  genome:
    id: 1828
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1647093846268857, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.724422444204448, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3258339051140235, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1183001744266154, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3097049862665859, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.006444728446254155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8624046692911551, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3534883027559768, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4826049057062437, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8038167750407699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9219567926319822, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9336808344297005, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7839024108094458, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.17198912044189352, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3392135787967323, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.90790336823338, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5930734721246829, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4037833643206039, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.708057508696649, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4032464691515665, enabled: true}
history:
  - [0, 0.8353246050143495, 0.023285432575723443, 0.12073897731094532, 0, 96, 3, 6, 20, 0]
  - [1, 1.302351893519576, 0.05702846342733896, 0.20506862076813792, 0, 185, 4, 6, 20, 0]
  - [2, 1.302351893519576, 0.11319723326694506, 0.2683121947646029, 0, 200, 6, 6, 20.01, 0.01]
  - [3, 1.302351893519576, 0.18368362127099702, 0.3217093929657313, 0, 300, 6, 6, 20, 0]
  - [4, 1.6898265817498626, 0.23483319718495085, 0.4059970997543803, 0, 404, 4, 6, 20, 0]
  - [5, 1.6898265817498626, 0.1868458621101627, 0.35533520881065117, 0, 500, 6, 6, 20, 0]
  - [6, 1.861372310191019, 0.3419587818694152, 0.48847730425119784, 0, 664, 6, 6, 20, 0]
  - [7, 1.861372310191019, 0.4638435172634449, 0.51512512758939, 0, 700, 6, 6, 20, 0]
  - [8, 7.123060631327181, 0.5656843792407922, 0.9083221379124071, 0, 815, 8, 6, 20, 0]
  - [9, 7.123060631327181, 0.5198230195213681, 0.8447658797454759, 0, 900, 9, 6, 20, 0]
  - [10, 7.123060631327181, 0.7675580350821686, 1.1058993735641012, 0, 1051, 10, 6, 20, 0]
  - [11, 7.123060631327181, 0.7178143006890333, 1.1232823994397736, 0, 1116, 11, 6, 20, 0]
  - [12, 7.123060631327181, 0.6559000975459008, 1.1042112146497394, 0, 1224, 8, 6, 20, 0]
  - [13, 8.297399834390397, 0.7747401666028266, 1.3310387939296167, 0, 1369, 8, 6, 20, 0]
  - [14, 8.63799228678955, 0.7806710703749965, 1.542372573755356, 0, 1446, 8, 6, 20, 0]
  - [15, 8.63799228678955, 0.6923800775292134, 1.1912329610492018, 0, 1516, 10, 6, 20, 0]
  - [16, 8.63799228678955, 0.560909947478228, 1.2160495013525985, 0, 1624, 8, 6, 20, 0]
  - [17, 8.681015617266578, 0.702085260460885, 1.4441368595101347, 0, 1732, 8, 6, 20, 0]
  - [18, 10, 0.851303651079557, 1.605042184905744, 0, 1828, 10, 6, 20.02, 0.02]
  - [19, 10, 0.8100313877036293, 1.4951348122235142, 0, 1910, 11, 6, 19.99, 0.02]
  - [20, 10, 0.7053144369324703, 1.2727718538007622, 0, 2026, 8, 6, 20, 0]
  - [21, 10, 0.7141407458653789, 1.3824268981191261, 0, 2113, 8, 6, 20, 0]
  - [22, 10, 0.9398833396415529, 1.5159184842398203, 0, 2212, 8, 6, 20, 0]
  - [23, 10, 0.749198014640313, 1.4146480196059101, 0, 2314, 7, 6, 20, 0]
  - [24, 10, 0.7389113138730106, 1.3654469188981535, 0, 2400, 8, 6, 20.01, 0.01]
  - [25, 10, 0.7182485863515096, 1.507877625830349, 0, 2500, 6, 6, 20, 0]
  - [26, 10, 0.5458139091999906, 1.1643908555504192, 0, 2600, 4, 6, 20, 0]
  - [27, 10, 0.8019469774269639, 1.5666382993220294, 0, 2700, 5, 6, 20, 0]
  - [28, 10, 0.643607026005653, 1.383778478163896, 0, 2800, 5, 6, 20, 0]
  - [29, 10, 0.6392880254298664, 1.2303879170609118, 0, 2900, 7, 6, 20, 0]
  - [30, 10, 0.5892307316716129, 1.2408381625725362, 0, 3000, 8, 6, 20, 0]
  - [31, 10, 0.5590532891263329, 1.2338248322472074, 0, 3100, 7, 6, 20, 0]
  - [32, 10, 0.6255206411878055, 1.2253957246756348, 0, 3200, 7, 6, 20, 0]
  - [33, 10, 0.6474855231756169, 1.2833753529726764, 0, 3300, 8, 6, 20, 0]
  - [34, 10, 0.6884696017530296, 1.406735958735878, 0, 3400, 10, 6, 20, 0]
  - [35, 10, 1.2809135297771368, 2.1010056946211693, 0, 3500, 9, 6, 20, 0]
  - [36, 10, 0.8209474206974082, 1.7122806346453021, 0, 3600, 10, 6, 20, 0]
  - [37, 10, 0.8456481101785446, 1.7993297855647628, 0, 3753, 9, 6, 20, 0]
  - [38, 10, 0.8084217801752839, 1.5699970756039685, 0, 3800, 10, 6, 20, 0]
  - [39, 10, 0.8621251324965948, 1.6376304467887914, 0, 3900, 8, 6, 20, 0]
  - [40, 10, 0.8301258029129879, 1.818244685226933, 0, 4000, 10, 6, 20, 0]
  - [41, 10, 1.0024594668480766, 1.8856785731325447, 0, 4100, 8, 6, 20, 0]
  - [42, 10, 0.7845326474927387, 1.6248131194686088, 0, 4200, 10, 6, 20, 0]
  - [43, 9.99538557311489, 0.6624878018137881, 1.6038804756325724, 0, 4340, 9, 6, 20.01, 0.01]
  - [44, 9.99538557311489, 0.7452521073048899, 1.4737770763838831, 0, 4400, 9, 6, 20, 0]
  - [45, 9.99538557311489, 0.8453195830710526, 1.5482848479631564, 0, 4500, 7, 6, 20, 0]
  - [46, 9.99538557311489, 0.9181808826859303, 1.357337166260024, 0, 4600, 7, 6, 20, 0]
  - [47, 9.99538557311489, 0.7564573590583347, 1.3529296973635234, 0, 4700, 8, 6, 20.01, 0.01]
  - [48, 9.99538557311489, 0.5672157194460397, 1.252711114363811, 0, 4800, 7, 6, 20, 0]
  - [49, 9.99538557311489, 0.7683283855355088, 1.3344080665456968, 0, 4900, 7, 6, 20, 0]
  - [50, 9.99538557311489, 0.6402871705114773, 1.363996485094881, 0, 5000, 7, 6, 20, 0]
  - [51, 9.99538557311489, 0.7890220499124933, 1.3165655200723703, 0, 5100, 8, 6, 20, 0]
  - [52, 9.99538557311489, 0.6560152871252231, 1.3067722144568896, 0, 5200, 7, 6, 20.02, 0.02]
  - [53, 9.99538557311489, 0.6972345227719247, 1.3465511053868982, 0, 5300, 9, 6, 20.01, 0.02]
  - [54, 9.99538557311489, 0.754295350452655, 1.4071038118806587, 0, 5400, 9, 6, 19.94, 0]
  - [55, 9.99538557311489, 0.6792109375004073, 1.3166706881396206, 0, 5500, 11, 6, 19.94, 0]
  - [56, 9.99538557311489, 0.6745140154115086, 1.303762626875738, 0, 5600, 13, 6, 19.81, 0]
  - [57, 9.99538557311489, 0.8741763958050212, 1.5420821205347865, 0, 5700, 12, 6, 19.65, 0]
  - [58, 10, 1.0662372962786495, 1.923761829311332, 0, 5807, 10, 6, 19.6, 0]
  - [59, 10, 0.9788395023283911, 2.168308057132539, 0, 5900, 9, 6, 19.75, 0]
  - [60, 10, 0.6773459402050936, 1.6177939097225462, 0, 6000, 11, 6, 19.69, 0.01]
  - [61, 10, 0.9661982194097912, 1.9833935813835095, 0, 6100, 13, 6, 19.67, 0]
  - [62, 10, 0.9763103274855561, 2.13475243721178, 0, 6209, 10, 6, 19.86, 0]
  - [63, 10, 1.2021361119200717, 2.2287370299961493, 0, 6300, 12, 6, 19.73, 0]
  - [64, 10, 0.9659697917809166, 2.010432929523457, 0, 6400, 11, 6, 19.9, 0]
  - [65, 10, 0.9438349109975246, 1.9678398866979598, 0, 6500, 13, 6, 19.85, 0]
  - [66, 10, 0.7919762528139651, 1.6511979679488404, 0, 6600, 13, 6, 19.79, 0]
  - [67, 10, 0.7712193349847547, 1.573815098961811, 0, 6700, 12, 6, 19.68, 0]
  - [68, 10, 0.9370033363865854, 1.6767522000378143, 0, 6800, 12, 6, 19.82, 0]
  - [69, 10, 0.8868914108771777, 1.9850036171130565, 0, 6900, 10, 6, 19.92, 0]
  - [70, 10, 0.871912350944427, 1.7733284778860048, 0, 7000, 12, 6, 19.91, 0]
  - [71, 10, 0.8827226043180856, 1.9288352527635986, 0, 7100, 11, 6, 19.87, 0]
  - [72, 10, 0.7815752773651693, 1.6381915683861494, 0, 7200, 10, 6, 19.93, 0]
  - [73, 10, 0.9026223774069231, 1.724562446331667, 0, 7300, 13, 6, 19.93, 0.01]
  - [74, 10, 0.7215046089975584, 1.6093043427343963, 0, 7400, 12, 6, 19.95, 0]
  - [75, 10, 0.8740143512052329, 1.5792893198662277, 0, 7500, 11, 6, 19.87, 0]
  - [76, 10, 0.854131390809694, 1.819668129616571, 0, 7600, 10, 6, 19.83, 0]
  - [77, 10, 0.6346481557639335, 1.4334951806812382, 0, 7700, 9, 6, 19.9, 0]
  - [78, 10, 0.6873875255611891, 1.2628096293114242, 0, 7800, 7, 6, 20, 0]
  - [79, 10, 0.6841633429950074, 1.301717504692192, 0, 7900, 7, 6, 20, 0]
  - [80, 10, 0.8204652302323063, 1.3663809826576971, 0, 8000, 6, 6, 20, 0]
  - [81, 10, 0.7771077580274306, 1.2907930160763053, 0, 8100, 7, 6, 20, 0]
  - [82, 10, 0.8187083036709525, 1.308360786440897, 0, 8200, 7, 6, 20, 0]
  - [83, 10, 0.8512415365017602, 1.627267687448169, 0, 8300, 8, 6, 20, 0]
  - [84, 10, 0.8719498372534739, 1.718336039474378, 0, 8400, 10, 6, 20, 0]
  - [85, 10, 1.0007888747992137, 2.0238457729674693, 0, 8500, 8, 6, 20, 0]
  - [86, 10, 0.7000206502943093, 1.4619340752273098, 0, 8600, 7, 6, 20, 0]
  - [87, 10, 0.746076829772884, 1.516277903120381, 0, 8700, 8, 6, 20, 0]
  - [88, 10, 0.6206343512022552, 1.3005968348298813, 0, 8800, 9, 6, 20, 0]
  - [89, 10, 0.6639838546976484, 1.3221415882337193, 0, 8900, 9, 6, 20, 0]
  - [90, 10, 0.787174358464572, 1.5324132386915952, 0, 9000, 8, 6, 20, 0]
  - [91, 10, 0.6764819521847899, 1.4554850660123735, 0, 9100, 8, 6, 20, 0]
  - [92, 10, 0.5820109578581018, 1.1952707065364987, 0, 9200, 7, 6, 20, 0]
  - [93, 10, 0.748229877463559, 1.2440947513616025, 0, 9300, 6, 6, 20, 0]
  - [94, 10, 0.7722633756356667, 1.5139842161017065, 0, 9400, 6, 6, 20, 0]
  - [95, 10, 0.6831387817393397, 1.4372760001338356, 0, 9500, 7, 6, 20, 0]
  - [96, 10, 0.7566512919450855, 1.4063794952822686, 0, 9600, 7, 6, 20, 0]
  - [97, 10, 0.7853521918443112, 1.416970043344549, 0, 9700, 8, 6, 20, 0]
  - [98, 10, 0.735832104576201, 1.415484301295794, 0, 9800, 10, 6, 20, 0]
  - [99, 10, 0.9014835753066259, 1.490360551389194, 0, 9900, 12, 6, 20, 0]
# checksum 807f19c188fd31a7
