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

rng: 9839153119529952888 15074107659904745769 4147421755545477781 10991019092096967910 12034973528701335821 10226602272301915668 8056378996546087893 10301599499758668964 1479456626162196714 10772720415036670286 5248565530330837107 15281947918067580063 1408721614086350703 10523276260601091801 5737433379113529700 331143281733393702 7241795760753615835 17157573938682089288 16545986817770462763 677367145075951399 665257047146143103 3393380882469931509 14934791514083067850 18047659529519572250 6176228052703280077 11239227976085317715 16516523420250871220 14333537127957083040 13889303594661718017 18273183366445174399 16870579751670472775 2784165674096052064 14147569825734969986 16534884613727407151 1822391976856341076 17598695259102915664 11459625633230181686 11640535613342681645 10894754202516108379 833562334126160567 15947215300019288748 7808478033680517924 2530668972976225754 9710559177967703388 3860856744647175019 17607581470546323735 11266432731783081070 7347231060529009730 14026858917423935938 5520106990429987601 13278342635439715358 15569058794660263384 5965957830975782936 8745433330188779889 9655442625018593462 671399132827734232 17692427227411547057 8259108490506377268 13183572523040533161 5408270965394367698 12999723436154231093 6876395216097137410 11348081718256939617 16554459543111611749 577005662416815491 16790318251055803605 3853126855087352901 1585673365679560941 11350056895889239051 9116477396629412107 18192641025651828510 15018596108795157228 15424379349729584953 15684246874080575793 16380042139727615412 6149066810929770491 530233187359806016 10144550424339519260 12180502013107907796 17752722690936818919 11963031287089321318 7992881940848349644 15583008003468349726 4694486141637356741 1438419482966789106 15961300302974089674 11629019691594799457 13956350035225219144 3009265644376853095 17867235275816877961 15654280821976586269 17820247935541800788 3927433640042612862 9215048294444432985 10866633716379497167 12679627407003343515 9527645010952620567 3010584376366602092 8377752264884214879 8289986850153832113 55021072052172413 17456437527278575647 8987863157900652183 5222342564156399181 2878436522509439652 15800149810158382671 4359533643314204194 12424095069789584069 3687185504639190062 15890395630390637232 13885811729754989587 10969900752243955256 9733822185271062554 9782960865147956945 11892090668613457817 14610861671274382770 2791371258429460586 14601116917388421034 15392408462045707818 13918284180391589641 4265781011449659258 15384412884072695308 4347857533232301084 3081508729876706573 6071277176172941885 16328003345477727041 16186965752745216092 9088140532391239882 15263708942175148769 16128559408910634148 3543595234957331079 14801835338948263375 13740854460297615814 6638364468409619589 635327896069531726 15968421783305710741 9412652492081378483 8624602538972331305 9400998185639797639 16883535326374462753 10699687105293697513 11021813946177616025 1173502487152839409 1374780684409120764 16591979813323624191 6404205504437795580 12351517118293980075 13976879153136273716 9944976616981832139 3567992858196664089 999009307747993576 7100930226387515890 5687578319679719950 15740789226388028686 15262675637637524052 4279740984109293973 9402894213869089577 10443187176662087373 13108563341379300211 16113633644459062577 11797225682789664022 13627225632504457285 6731216535608592464 18237655044681899720 380896982790132000 10789908660074693164 10830128405134863976 2106356399335506111 5519615588690388875 5319277861065653136 7997297487649735366 1957505113866381817 8522956738243193317 15903581240878790606 9486349694341750048 11165237122905053849 8508161068609357577 18148458515482705342 17038543007112200646 16741678926849287684 14794986072361959669 13843266876193091193 8952755632776315632 2835065995289650618 1974790827469980465 370504063378521027 14558412883066709126 11605184521613502155 10325900752171817099 8375881653788269526 4302737639946082372 13848524729695873560 793735953323787719 17928765277546434506 4140557354397647467 2059289725478560594 14628601044949281797 17588064440128510011 7916706551832587299 4476302122546564643 6398695886842322215 4529040804894620731 274088080702342015 5393314762423891250 2978884810544182056 8705190181358915516 78690331481288679 6019416436647495831 784189314290591301 12953025472706867054 417506660698977200 13204179038487611480 4429954037895389993 17590777437043094003 17458781762082283459 13867025366262637338 11515971373366995999 229726030106384924 4863887582807774974 7112332383612485606 7522462350001215313 6766837700059637983 2152212931452593298 15113521225020357943 13379098521109077365 3485922357654138607 8421973764422881290 1401825513824927668 11690189553290369385 11956297406822887278 1681089768495994546 6457890299111910056 13824789884639899034 12648476503549009005 5385744856621876587 12487217345995671539 1027233386169945108 3067332897738447624 18045749619243096556 12772483573558302716 5241733256233133736 17307745795758894561 15894896451250941760 7521713403969946947 16757750870563583960 3032377989925462879 5470411545592499179 8886445695285487890 10893392977669049127 2827025627406145587 11963368719633497858 17241026046759480566 4296173182618387575 3145678792359309865 15206895407707061062 571780529616728137 10534319482101979580 3479103079906914259 12797999101788096412 6254680204294154987 889327957992473182 111975097899485502 2620388190708952771 3938300044643544376 9813084166196420447 8578270690958898976 5795273724397959974 2026997736914936982 14073189433121606125 13740598264347759242 9019894815014384926 15789431157963650712 14153673035081531928 9829349519159434204 9915165169741547802 10186949408022251525 12238249889970745404 6703641876304103478 7303270266175141187 9154143496848681549 17943897813736605321 1242413145386702244 13370359762998121531 15235056169201090465 10491347664555302883 15398474663851878257 2642343544310087453 18273083237444392064 17611151666507367299 6750549827315016520 10595036042422143681 1353527918866811243 14960775433556448725 5369712194795901336 12540484320502121523 7636051232306472471 18317765306185241883 10208427712231928449 4339146519663325679 2158625514378982962 6801112466555031044 13472298150335845947 2877522944677501121 4089759990326128140 17637290629302464496 14990431261614964542 17445698135069252731 5353557867199281860 3142906915434505956 9001809841503487489 12506859203976879515 1054107319444624041 226
next_genome_id: 10000
next_species_id: 23
threshold: 6
innovations:
  next_node: 12
  next_innovation: 20
  connections: [[0, 5, 0], [0, 6, 5], [0, 10, 16], [1, 5, 1], [1, 6, 6], [1, 7, 10], [1, 9, 14], [2, 5, 2], [2, 6, 7], [2, 8, 12], [3, 5, 3], [3, 6, 8], [4, 5, 4], [4, 6, 9], [4, 11, 18], [7, 6, 11], [8, 6, 13], [9, 5, 15], [10, 5, 17], [11, 6, 19]]
  splits: [[0, 5, 10], [1, 5, 9], [1, 6, 7], [2, 6, 8], [4, 6, 11]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.730624872686164, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6599896898062855, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.78731916369544, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.660989367053368, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.923847568007907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1880764399122234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4087716873462015, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21031609696779796, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1246093394708874, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.062505583659051, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.814717902327602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2666988113995088, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.60786247208664, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2974746785434075, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.8375335795419465, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.92086897712058, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9796660531026686, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0062756527040152416, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18899661373393717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6889410479170495, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.8999388571172866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16240724812342372, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.977615517526306, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.7842321599037976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.559168434821957, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8353038762229521, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3522183537292524, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10116663011828926, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8473484623230736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.526478623199633, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.6559454171793355, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.19397116826724628, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.477236801033889, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.095601958680035, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.723640388547811, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1470682526494043, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3522183537292524, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10116663011828926, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8473484623230736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6594223007979476, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.015481138574187, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7406334798975416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.0516788579571745, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.660989367053368, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.4468174230565136, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.999131788513218, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2514242625048254, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21031609696779796, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5986319641401454, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.03253426067059295, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.6646718795208155, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.36556445982889435, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.165772046529867, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2520255901828742, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7483955936624396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7208450230355048, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.630184639799976, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12299625008949419, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8473484623230736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.1591936687380726, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.6559454171793355, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6142064391458508, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.1315323819238956, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06729922265485966, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2129492346305284, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.92086897712058, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7573813514299067, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12299625008949419, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1136283485502436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6594223007979476, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.6559454171793355, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.43241295202419056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.0516788579571745, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06729922265485966, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.4468174230565136, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8083214714585261, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.561418580538926, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21031609696779796, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1246093394708874, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.062505583659051, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.618142789084956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.013688557549255909, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -6.018623615892843, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11738735764312658, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6255507844083557, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.92086897712058, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.043933141614712, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7055694890307351, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7899532113439071, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.962134811377432, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.6559454171793355, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.36556445982889435, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.193179402266032, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06729922265485966, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.4360256350747465, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.92086897712058, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9418335550090311, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7055694890307351, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1136283485502436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.383135581045495, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.7516333425655874, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6789620633032168, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.7889679851474676, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.602677373493993, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.4622394513379717, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4259346218928053, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.33533304097767747, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.32342305411537614, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0620373391533664, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.702214325765264, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.6559454171793355, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8305369945077649, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.477236801033889, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06729922265485966, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.723640388547811, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.92086897712058, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9418335550090311, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12299625008949419, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21514751532013676, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6594223007979476, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.7599737885816324, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2666988113995088, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.1308201521840164, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4681294916782615, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.8375335795419465, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.478105277745313, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.534599645643256, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.33701188344305333, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5660055124373413, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.40048316898779, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.3926522227343363, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.27420828841633677, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0498688764112183, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4660843737464768, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6222099659521825, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.221513347563376, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.333305226874275, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12299625008949419, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7289945954460781, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6594223007979476, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.8325955113434573, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3512521239791797, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.477236801033889, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06729922265485966, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.8486623376950653, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.92086897712058, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9418335550090311, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1366752032323952, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21514751532013676, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6594223007979476, enabled: true}
  - id: 9915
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
      - {innovation: 0, source: 0, target: 5, weight: -4.015481138574187, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2277164319043141, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.1018233680693634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3481315699571588, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0941888594247167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.999131788513218, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.29648055720395394, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21031609696779796, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.37044363536953784, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.9817039072258225, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.037215474205684, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.13018574290269358, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2316835497005236, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4660843737464768, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.113590783581566, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.92086897712058, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.33533304097767747, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8649603693728309, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7899532113439071, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.812458045385598, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.847100603096851, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.013688557549255909, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4364124311938298, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4660843737464768, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6255507844083557, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0093671906117345, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3522183537292524, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7055694890307351, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7899532113439071, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.863369840785997, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -5.362470343348651, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9357960325759311, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.1018233680693634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.21000376460650877, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.211464307239235, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.804985865466287, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2514242625048254, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21031609696779796, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8834019708827864, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.062362937315427, enabled: true}
  - id: 9919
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
      - {innovation: 0, source: 0, target: 5, weight: -4.015481138574187, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8417313617805045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35320768245795775, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.44651391291287745, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.58139091917608, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5027408239454427, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2514242625048254, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.52304612088182, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.37044363536953784, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.062362937315427, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0709040440289463, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.02206154409476846, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.308031192627741, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06729922265485966, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.4968788162064777, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.250247665567718, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.33533304097767747, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8848082771777975, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4051815723239938, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6594223007979476, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.366802472935064, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.36556445982889435, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.477236801033889, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14800064952768677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.723640388547811, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.92086897712058, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9338359703707091, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4467981902309408, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21514751532013676, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6594223007979476, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.937517851338276, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.19397116826724628, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.977615517526306, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7332561154418065, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.6608717115691105, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.147533984123458, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3522183537292524, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3619428082634818, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8473484623230736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.019310648592592, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.6559454171793355, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4578717650279564, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.165772046529867, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.660989367053368, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.633621536866716, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.69488938790829, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.27333169919872624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21031609696779796, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.114911940109485, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.062505583659051, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.8568360461223716, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4676373323734473, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.776526331732736, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7925930435894144, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.657490136272978, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0093671906117345, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.06926126478288354, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3118068210339679, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8473484623230736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.807096559937096, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.6559454171793355, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6599896898062855, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.78731916369544, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06729922265485966, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.196241958560697, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1880764399122234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4087716873462015, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12299625008949419, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5179638308206693, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.062505583659051, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.3782645197986527, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.36556445982889435, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.165772046529867, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06729922265485966, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7483955936624396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8957836027712966, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.10152858015407129, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12299625008949419, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8473484623230736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.9529354443819558, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.7516333425655874, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.19397116826724628, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.977615517526306, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3481315699571588, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.657490136272978, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0093671906117345, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2870282569667596, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10116663011828926, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9881012156526732, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.317295472605326, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.9141557876620574, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2465556910487034, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.413410921616442, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.44651391291287745, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.723640388547811, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.147533984123458, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9338359703707091, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5673189519645727, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8057077882267594, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6594223007979476, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.9141557876620574, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30258031461510493, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.57071414491698, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06729922265485966, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.689893752983301, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.92086897712058, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9418335550090311, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12299625008949419, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21514751532013676, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.2431975938625817, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.6559454171793355, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.43241295202419056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.1315323819238956, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5798926208394328, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.0062506486575025, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.92086897712058, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9418335550090311, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.05207849781557691, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1136283485502436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.782721586542499, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.618142789084956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.36556445982889435, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.165772046529867, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06729922265485966, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7483955936624396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8957836027712966, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.890249525933174, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12299625008949419, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7899532113439071, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.727389624781029, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.7758174984516897, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0232587836889118, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8840255005546973, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.602677373493993, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.2309590880994166, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1583591006202743, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.33533304097767747, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44901778267633236, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4051815723239938, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.27468760156593, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.7758174984516897, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.36556445982889435, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.308031192627741, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06729922265485966, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.2309590880994166, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1583591006202743, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9418335550090311, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12299625008949419, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8473484623230736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.6148415107775715, enabled: true}
  - id: 9934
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
      - {innovation: 0, source: 0, target: 5, weight: -4.026101282438248, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.013688557549255909, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.193179402266032, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.831184509161133, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4478447545314823, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3074279404149693, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3522183537292524, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7055694890307351, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7899532113439071, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.962134811377432, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.730624872686164, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6599896898062855, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.949399301435589, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0267593298884552, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.4560812713491798, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.92086897712058, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9796660531026686, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0062756527040152416, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2616179365542114, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.438076270596796, enabled: true}
  - id: 9936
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
      - {innovation: 0, source: 0, target: 5, weight: -3.9141557876620574, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.13018574290269358, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3128228376322078, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7068335351464194, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.689893752983301, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.147533984123458, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2514242625048254, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.49265135940686466, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8854819338081337, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.3714619456995956, enabled: true}
  - id: 9937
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
      - {innovation: 0, source: 0, target: 5, weight: -4.331777341175978, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6584014063405319, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.016422010580531, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11738735764312658, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.8343294197597015, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5200041923457567, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.612723439535424, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9286050005339019, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.30132626802405377, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.727389624781029, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.6559454171793355, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.013688557549255909, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.193179402266032, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06729922265485966, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6255507844083557, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.521804869273666, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.515914494813147, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7055694890307351, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.812797028974238, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6594223007979476, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.6559454171793355, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6599896898062855, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2445853570671812, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.660989367053368, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.923847568007907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1880764399122234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.459103599282599, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.30849692170355814, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2918742355009631, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6594223007979476, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.730624872686164, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6599896898062855, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -6.1631486126225585, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.660989367053368, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.923847568007907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9256901197148262, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4087716873462015, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16287687336876422, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1246093394708874, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.53972332797131, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.551604603828689, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.36556445982889435, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7918307958695343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.38223107343779694, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2129492346305284, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.92086897712058, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8094798810657685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11625991648100675, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4013449941716214, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6594223007979476, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.265072007759648, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15056208272509147, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.977615517526306, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.095601958680035, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.6608717115691105, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.999131788513218, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9211373641065306, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.08201685107543089, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.34938009517411894, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.062362937315427, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.540229395561531, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.21629546441873831, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.308031192627741, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11738735764312658, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2502054431267284, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.34320245562881335, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.648117563732268, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7055694890307351, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5433382674615534, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.727389624781029, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.840489889439678, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.866003326942944, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.776526331732736, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2974746785434075, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.657490136272978, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2049059699503637, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17455165292610997, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.05961184845382478, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0615294604287902, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.3714619456995956, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.650693690032603, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.36556445982889435, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.752030322104242, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.460920842982758, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.6608717115691105, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8957836027712966, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.890249525933174, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12299625008949419, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8473484623230736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.526478623199633, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.891862178867475, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30258031461510493, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.431019995497825, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1389947546147441, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.443349384838207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.15319621565704256, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2514242625048254, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.748823935335989, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1106672551506862, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6389354869437978, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.6559454171793355, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.14942548977551046, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.165772046529867, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06729922265485966, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7483955936624396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8957836027712966, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.890249525933174, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8154633661756007, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7929913709693541, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.804713222330039, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.3257596708326487, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2292481667094537, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.23371095855527, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1491142505489789, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.8375335795419465, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.478105277745313, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1327564678856185, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.13442693222497493, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5660055124373413, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.40048316898779, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.7516333425655874, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.13018574290269358, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.308031192627741, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4660843737464768, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6767882423939846, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.849113784190459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.45337500634790606, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9894805174801793, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4051815723239938, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6594223007979476, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.7516333425655874, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.19397116826724628, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.776526331732736, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3481315699571588, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.657490136272978, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0093671906117345, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17455165292610997, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3118068210339679, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0615294604287902, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.277051712478257, enabled: true}
  - id: 9951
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
      - {innovation: 0, source: 0, target: 5, weight: -3.689900201687992, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2666988113995088, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.1308201521840164, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.400621361851324, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.8375335795419465, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.478105277745313, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7892264883507066, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.32342305411537614, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0620373391533664, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.3714619456995956, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.540229395561531, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.013688557549255909, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.308031192627741, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7801754818819489, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2057561743557823, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.221513347563376, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7949144426753119, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3959094473460327, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8473484623230736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.202898846396267, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.6559454171793355, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.36556445982889435, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.808272567030961, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06729922265485966, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.723640388547811, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.92086897712058, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9418335550090311, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12299625008949419, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.919521957633225, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.58217517458418, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.6559454171793355, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.36556445982889435, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.186264779805381, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8319074577710027, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.723640388547811, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.92086897712058, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1782678382628471, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1695878877862091, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8473484623230736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6594223007979476, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.8999388571172866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6584014063405319, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.977615517526306, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26492534187136435, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6255507844083557, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.44480942250673994, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3522183537292524, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10116663011828926, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8473484623230736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.526478623199633, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.730624872686164, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6599896898062855, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.829238337169468, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0914898222085407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.8486623376950653, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.990120025096263, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8622362581301535, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3619428082634818, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4208981210953941, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.526478623199633, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.8984682711981367, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.36556445982889435, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.165772046529867, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06729922265485966, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7483955936624396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6464387826416664, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5771010696017562, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0062756527040152416, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18899661373393717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6594223007979476, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.847100603096851, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1652610748511141, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.193179402266032, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4660843737464768, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6255507844083557, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.92086897712058, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7112488587841093, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7055694890307351, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7899532113439071, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.7758174984516897, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1152145790141006, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7959486083109186, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.10564075593351914, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.2309590880994166, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1583591006202743, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.34121542163695207, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44901778267633236, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8473484623230736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.917194211948222, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.6559454171793355, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.36556445982889435, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3439240607712557, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1176688546987703, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.723640388547811, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3281139314888564, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9338359703707091, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0423834776152252, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8473484623230736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6594223007979476, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.6640798642542975, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6599896898062855, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.0516788579571745, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.29386170757554075, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.4468174230565136, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1880764399122234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4087716873462015, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21031609696779796, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1685663131899429, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.062505583659051, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.713164423144444, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2865221948759082, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.5687610157164684, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1491142505489789, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.723640388547811, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.478105277745313, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09044526565771016, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02516935037696222, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5627116328369951, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.3714619456995956, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.8386986015465268, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3301875141509281, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.1315323819238956, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4660843737464768, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2129492346305284, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.92086897712058, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8094798810657685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.05570677525112022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7289945954460781, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6594223007979476, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.6640798642542975, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.36556445982889435, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.976484881661415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.271123297201005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.4468174230565136, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1880764399122234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.342126850029622, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12299625008949419, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1246093394708874, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.062505583659051, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.295711925691604, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.36556445982889435, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.308031192627741, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.44651391291287745, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0941888594247167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7692018557980158, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2514242625048254, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9973178114358272, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8473484623230736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6594223007979476, enabled: true}
  - id: 9966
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
      - {innovation: 0, source: 0, target: 5, weight: -0.8887129739065001, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30258031461510493, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.413410921616442, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0864054556412648, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.689893752983301, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.147533984123458, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4087716873462015, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.05343322794665581, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.054762810295866, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.9311813793153583, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.730624872686164, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6599896898062855, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.949399301435589, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0914898222085407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.8626580864171483, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.147533984123458, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8622362581301535, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4576360694832722, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6516487882439566, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.6170976205309575, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.540229395561531, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.013688557549255909, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.199300360393469, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.44651391291287745, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0941888594247167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.999131788513218, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2514242625048254, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.20577098299251645, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.37044363536953784, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6594223007979476, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.9062748196581882, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.013688557549255909, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.413410921616442, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4660843737464768, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6255507844083557, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0858954062417179, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2514242625048254, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5065038075537933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.054762810295866, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.962134811377432, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.689900201687992, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.36556445982889435, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.105495380731544, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1491142505489789, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6971105600654015, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9072438403937686, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1193037292574779, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.33701188344305333, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1136283485502436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7087698246385914, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.023334607983986677, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.013688557549255909, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.308031192627741, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.44651391291287745, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2057561743557823, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.272359703405183, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.333305226874275, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12299625008949419, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7289945954460781, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6389354869437978, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7694024085553495, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.13018574290269358, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.277720434393312, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5300044857443191, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.489243751299501, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0093671906117345, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3808730088490981, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2120758070249275, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4051815723239938, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.3714619456995956, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.015481138574187, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8417313617805045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.1018233680693634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.12924145146433969, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7483955936624396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8957836027712966, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2514242625048254, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.11467829259135803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.37044363536953784, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.062362937315427, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.8999388571172866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.19397116826724628, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.308031192627741, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06729922265485966, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.2316445231814654, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.92086897712058, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5360312867902741, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12299625008949419, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8473484623230736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.526478623199633, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.6559454171793355, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.36556445982889435, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.832458294197714, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06729922265485966, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7483955936624396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8957836027712966, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.890249525933174, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.43464546564512463, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21042268372498463, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6594223007979476, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.6559454171793355, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2666988113995088, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.1308201521840164, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1491142505489789, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.8375335795419465, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5847643335549515, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.534599645643256, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12299625008949419, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.495574210521826, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.40048316898779, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.961040208304306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7069757072221055, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3128228376322078, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.602677373493993, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.4560812713491798, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.92086897712058, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9796660531026686, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1949456248761174, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4051815723239938, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.3714619456995956, enabled: true}
  - id: 9978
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
      - {innovation: 0, source: 0, target: 5, weight: -4.273044424159376, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2781217869797698, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.158701230916225, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.44651391291287745, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.689893752983301, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.147533984123458, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4630749101537126, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.371116423399545, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.054762810295866, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6389354869437978, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.7758174984516897, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0232587836889118, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.1315323819238956, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0587897636840594, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.2309590880994166, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.92086897712058, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11746999647473122, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44901778267633236, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2987007344713275, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.668479819577153, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.730624872686164, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6599896898062855, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.534585872576369, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.660989367053368, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.923847568007907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1880764399122234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4087716873462015, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21031609696779796, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1246093394708874, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.062505583659051, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.083622389600771, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.19397116826724628, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.949399301435589, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8552677690444084, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.6608717115691105, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6077167935880692, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8622362581301535, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3619428082634818, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6516487882439566, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.526478623199633, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.8200624954122477, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.36556445982889435, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.165772046529867, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.660989367053368, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7483955936624396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.643627683871526, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.27563291299609805, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12299625008949419, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9043444338482424, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.6599333561303755, enabled: true}
  - id: 9983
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
      - {innovation: 0, source: 0, target: 5, weight: 0.03692861688177529, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.866003326942944, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.5687610157164684, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.400621361851324, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7483955936624396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.92086897712058, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7892264883507066, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.32342305411537614, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0620373391533664, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.5066107000201328, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.6559454171793355, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.36556445982889435, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.924314170694133, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.134878944089245, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.723640388547811, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1470682526494043, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3522183537292524, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1695878877862091, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8473484623230736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6594223007979476, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.525706477895586, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6599896898062855, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.828409224383697, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4721121644877326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.5671614369585223, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1880764399122234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.890249525933174, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12299625008949419, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15060093058260915, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6594223007979476, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0194832115741446, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.19397116826724628, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.413410921616442, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.095601958680035, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.6608717115691105, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.4598353976230283, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5997684103301446, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.554942758421003, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.054762810295866, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.398333112519451, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.6559454171793355, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8303495812384322, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.477236801033889, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06729922265485966, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.723640388547811, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.34320245562881335, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9418335550090311, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12299625008949419, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7899532113439071, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.727389624781029, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.6559454171793355, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.43241295202419056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6467309243146997, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8319074577710027, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6492616373741, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2735394000416917, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9338359703707091, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6033889934452938, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8473484623230736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.317673151185091, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.248989758044384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30258031461510493, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.413410921616442, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.44651391291287745, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.494728485408653, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.9713126980237266, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9418335550090311, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8369403159584344, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.054762810295866, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.2235356577113645, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.6559454171793355, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.36556445982889435, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.477236801033889, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11738735764312658, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.400955544031498, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.34320245562881335, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9418335550090311, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12299625008949419, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7899532113439071, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.727389624781029, enabled: true}
  - id: 9991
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
      - {innovation: 0, source: 0, target: 5, weight: -2.8999388571172866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5720123433252635, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.090933303401198, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0152786794690867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3663939118623982, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.999131788513218, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.22348531350561024, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10116663011828926, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11502028256873253, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.062362937315427, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.6640798642542975, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6599896898062855, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.0516788579571745, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.660989367053368, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.4468174230565136, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1880764399122234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4087716873462015, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21031609696779796, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1246093394708874, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.1740280398191496, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.8999388571172866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.19397116826724628, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.1308201521840164, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.095601958680035, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.6608717115691105, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1470682526494043, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3522183537292524, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10116663011828926, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5660055124373413, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.40048316898779, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.3195782421150217, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.019251220823352344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.165772046529867, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06729922265485966, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7483955936624396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8957836027712966, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.890249525933174, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.30313963426344104, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9824138912897243, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6594223007979476, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.6640798642542975, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2639818231008844, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.731326136352989, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.602677373493993, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.4468174230565136, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0093671906117345, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3466264847419089, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21031609696779796, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.12174734512750107, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6314226413975006, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.6559454171793355, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.36556445982889435, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3128228376322078, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.8119926045169947, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7483955936624396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8957836027712966, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8633068381777117, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8649603693728309, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.0487347889737513, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.3714619456995956, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.847100603096851, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.37126883695992513, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.574695233970312, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4660843737464768, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6255507844083557, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1880764399122234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4087716873462015, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3309371687863951, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1246093394708874, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.2197708928195485, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8653558569015616, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.19397116826724628, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.977615517526306, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.095601958680035, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.213814720219272, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1470682526494043, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3522183537292524, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.24926168485669842, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8473484623230736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.25615770254582904, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.7516333425655874, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.19397116826724628, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.776526331732736, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3481315699571588, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.657490136272978, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0093671906117345, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17455165292610997, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3118068210339679, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0615294604287902, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.3714619456995956, enabled: true}
species:
  - id: 0
    best_fitness: 3.4175793956560203
    last_improved: 96
    created: 0
    members: [9900, 9901, 9902, 9903, 9904, 9905, 9906, 9907, 9908, 9909, 9910, 9911, 9912, 9913, 9914, 9915, 9917, 9918, 9919, 9920, 9921, 9922, 9923, 9924, 9925, 9926, 9927, 9928, 9929, 9930, 9931, 9933, 9934, 9935, 9936, 9937, 9938, 9940, 9941, 9942, 9943, 9944, 9946, 9947, 9948, 9949, 9950, 9951, 9952, 9953, 9954, 9955, 9956, 9957, 9958, 9961, 9962, 9963, 9964, 9965, 9966, 9967, 9968, 9969, 9971, 9973, 9974, 9975, 9976, 9977, 9978, 9979, 9980, 9981, 9982, 9984, 9985, 9986, 9987, 9988, 9989, 9990, 9991, 9992, 9994, 9995, 9997, 9999]
    representative:
      id: 9840
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -4.942680611626631, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.8417313617805045, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -5.78731916369544, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.6329213471764112, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.061726061606019, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.999131788513218, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.1832199770111771, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.21031609696779796, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.7468269029052692, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -3.666620866428526, enabled: true}
  - id: 20
    best_fitness: 1.0515780172765779e-118
    last_improved: 97
    created: 97
    members: [9970, 9972, 9983, 9996, 9998]
    representative:
      id: 9866
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -4.015481138574187, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.8417313617805045, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -5.78731916369544, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.2251885650732954, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.0941888594247167, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.999131788513218, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.2960673024737885, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.21031609696779796, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.1246093394708874, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.5219671569010089, enabled: true}
  - id: 21
    best_fitness: 0
    last_improved: 98
    created: 98
    members: [9932, 9939, 9945, 9960, 9993]
    representative:
      id: 9884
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
        - {innovation: 0, source: 0, target: 5, weight: 0.5324592384935558, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.866003326942944, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -5.17530867740363, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.4660843737464768, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.689893752983301, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.92086897712058, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.9418335550090311, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.12299625008949419, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.6731759063415561, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -3.6594223007979476, enabled: true}
  - id: 22
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9916, 9959]
    representative:
      id: 9916
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -4.037215474205684, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.13018574290269358, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.2316835497005236, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.4660843737464768, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.113590783581566, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.92086897712058, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.33533304097767747, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.8649603693728309, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.7899532113439071, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -7.812458045385598, enabled: true}
champion:
  fitness: 3.4175793956560203
  generation: 96
  genome:
    id: 9613
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.730624872686164, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6599896898062855, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.78731916369544, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.660989367053368, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.923847568007907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1880764399122234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4087716873462015, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21031609696779796, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1246093394708874, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.062505583659051, enabled: true}
history:
  - [0, 1.8353762253647846e-195, 1.8353762253647846e-197, 0, 0, 52, 1, 6, 10, 0]
  - [1, 0.10781187490482218, 0.0010781187490482218, 0.010727146110120867, 0, 112, 1, 6, 10, 0]
  - [2, 0.11226952566826745, 0.0022008140057308964, 0.01540892226454807, 0, 215, 1, 6, 10, 0]
  - [3, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 300, 1, 6, 10, 0]
  - [4, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 400, 1, 6, 10, 0]
  - [5, 0.11226952566826745, 0.0011227048111351588, 0.01117067580113043, 0, 500, 1, 6, 10, 0]
  - [6, 0.27145863207889986, 0.003837281577471673, 0.02912417592541369, 0, 647, 1, 6, 10, 0]
  - [7, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 700, 1, 6, 10, 0]
  - [8, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 800, 2, 6, 10, 0]
  - [9, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 900, 1, 6, 10, 0]
  - [10, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 1000, 1, 6, 10, 0]
  - [11, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 1100, 2, 6, 10, 0]
  - [12, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 1200, 1, 6, 10, 0]
  - [13, 0.27145863207889986, 0.0027145863208038945, 0.027009792861263916, 0, 1300, 1, 6, 10.01, 0.01]
  - [14, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 1400, 1, 6, 10, 0]
  - [15, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 1500, 1, 6, 10, 0]
  - [16, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 1600, 1, 6, 10, 0]
  - [17, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 1700, 1, 6, 10, 0]
  - [18, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 1800, 1, 6, 10, 0]
  - [19, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 1900, 1, 6, 10, 0]
  - [20, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 2000, 1, 6, 10, 0]
  - [21, 0.27145863207889986, 0.0027195880410998225, 0.027009336013845177, 0, 2100, 1, 6, 10, 0]
  - [22, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 2200, 1, 6, 10, 0]
  - [23, 0.27145863207889986, 0.00271458632113138, 0.02700979286123097, 0, 2300, 1, 6, 10.01, 0.01]
  - [24, 0.27145863207889986, 0.00271458632079118, 0.027009792861265182, 0, 2400, 1, 6, 10.01, 0.05]
  - [25, 0.27145863207889986, 0.0027145863207889993, 0.027009792861265366, 0, 2500, 1, 6, 10, 0]
  - [26, 0.27145863207889986, 0.0027145901096643625, 0.027009792480495422, 0, 2600, 1, 6, 10, 0]
  - [27, 1.0088925335287813, 0.015633395007438756, 0.10710153295363488, 0, 2755, 1, 6, 10, 0]
  - [28, 1.0088925335287813, 0.01011970717782891, 0.10038090487858785, 0, 2800, 2, 6, 10, 0]
  - [29, 1.0088925335287813, 0.010088925335301447, 0.10038353962517921, 0, 2900, 1, 6, 10, 0]
  - [30, 1.0088925335287813, 0.019376727570415492, 0.13575533472629134, 0, 3000, 1, 6, 10, 0]
  - [31, 1.0088925335287813, 0.010088925335287813, 0.10038353962518083, 0, 3100, 1, 6, 10, 0]
  - [32, 1.0088925335287813, 0.010088925335708803, 0.10038353962513825, 0, 3200, 1, 6, 10, 0]
  - [33, 1.0088925335287813, 0.010088925335287813, 0.10038353962518083, 0, 3300, 1, 6, 10.01, 0.01]
  - [34, 1.0088925335287813, 0.010088925335289888, 0.10038353962518042, 0, 3400, 1, 6, 10, 0]
  - [35, 1.0088925335287813, 0.018082595940056234, 0.12683880080444443, 0, 3500, 1, 6, 10, 0]
  - [36, 1.0088925335287813, 0.010095177485665295, 0.10038293053389415, 0, 3600, 1, 6, 10, 0]
  - [37, 1.0088925335287813, 0.01008911088560345, 0.10038352099364739, 0, 3700, 1, 6, 10, 0]
  - [38, 1.0088925335287813, 0.010227052328895621, 0.10037906529450766, 0, 3800, 1, 6, 10, 0]
  - [39, 1.0088925335287813, 0.01040102446264406, 0.1004000581259362, 0, 3900, 1, 6, 10, 0]
  - [40, 1.0088925335287813, 0.010102815494975517, 0.10038218886740954, 0, 4000, 1, 6, 10, 0]
  - [41, 1.0088925335287813, 0.010088925388903491, 0.10038353961979203, 0, 4100, 1, 6, 10, 0]
  - [42, 1.0088925335287813, 0.01019870665460818, 0.10037554336415505, 0, 4200, 1, 6, 10, 0]
  - [43, 1.0088925335287813, 0.01569721072398383, 0.1063154295837502, 0, 4300, 1, 6, 10, 0]
  - [44, 1.0088925335287813, 0.012261084354111107, 0.1024693088051108, 0, 4400, 1, 6, 10, 0]
  - [45, 1.0088925335287813, 0.0100889368071595, 0.10038353847227878, 0, 4500, 1, 6, 10, 0]
  - [46, 1.0088925335287813, 0.010089350074708325, 0.10038349698794573, 0, 4600, 1, 6, 10, 0]
  - [47, 1.0088925335287813, 0.010513074209998923, 0.100429234152477, 0, 4700, 1, 6, 10, 0]
  - [48, 1.0088925335287813, 0.019752591364364396, 0.13830083401283766, 0, 4800, 1, 6, 10, 0]
  - [49, 1.0088925335287813, 0.01689450028981236, 0.12049823815593205, 0, 4900, 1, 6, 10, 0]
  - [50, 1.0088925335287813, 0.010089598442331904, 0.1003834721133245, 0, 5000, 1, 6, 10, 0]
  - [51, 1.0088925335287813, 0.01018252182053277, 0.10037845247701638, 0, 5100, 1, 6, 10.01, 0.01]
  - [52, 1.0088925335287813, 0.019770117643798362, 0.1384208520964497, 0, 5200, 1, 6, 10, 0]
  - [53, 1.314645635130338, 0.025854055477234704, 0.16576756606566306, 0, 5304, 1, 6, 10, 0]
  - [54, 1.314645635130338, 0.013146513532021278, 0.13080558337453244, 0, 5400, 1, 6, 10, 0]
  - [55, 1.314645635130338, 0.01314645635130338, 0.13080558912017437, 0, 5500, 2, 6, 10, 0]
  - [56, 1.314645635130338, 0.014878812713062083, 0.13176364539710736, 0, 5600, 3, 6, 10, 0]
  - [57, 1.314645635130338, 0.013146456351304334, 0.13080558912017415, 0, 5700, 1, 6, 10, 0]
  - [58, 1.314645635130338, 0.013146456970193501, 0.13080558905797332, 0, 5800, 1, 6, 10, 0]
  - [59, 3.0676386042195096, 0.06127528525158448, 0.37160612630776607, 0, 5944, 1, 6, 10, 0]
  - [60, 3.0676386042195096, 0.030682796888467888, 0.3052255495001128, 0, 6000, 1, 6, 10, 0]
  - [61, 3.0676386042195096, 0.04109745894551591, 0.3213205123853751, 0, 6100, 1, 6, 10, 0]
  - [62, 3.0676386042195096, 0.030676514197785623, 0.30522617440052413, 0, 6200, 3, 6, 10, 0]
  - [63, 3.0676386042195096, 0.03339097239172783, 0.3061470347937636, 0, 6300, 1, 6, 10.01, 0.01]
  - [64, 3.0676386042195096, 0.030676540437110572, 0.30522617176476174, 0, 6400, 1, 6, 10, 0]
  - [65, 3.0676386042195096, 0.03067638631197805, 0.3052261872510564, 0, 6500, 3, 6, 10, 0]
  - [66, 3.0676386042195096, 0.030676401577418248, 0.3052261857168606, 0, 6600, 2, 6, 10, 0]
  - [67, 3.0676386042195096, 0.030676386098697526, 0.3052261872724902, 0, 6700, 1, 6, 10.01, 0.01]
  - [68, 3.0676386042195096, 0.030739003633901453, 0.3052205297972625, 0, 6800, 2, 6, 10, 0]
  - [69, 3.0676386042195096, 0.030676600538817236, 0.3052261657279091, 0, 6900, 2, 6, 10, 0]
  - [70, 3.0676386042195096, 0.030766506974509677, 0.3052184468267962, 0, 7000, 1, 6, 10, 0]
  - [71, 3.0676386042195096, 0.031058408467151192, 0.3052108052757343, 0, 7100, 2, 6, 10, 0]
  - [72, 3.0676386042195096, 0.041562943525650785, 0.32124370910574973, 0, 7200, 1, 6, 10, 0]
  - [73, 3.0676386042195096, 0.03975224654274777, 0.31742865220550237, 0, 7300, 1, 6, 10, 0]
  - [74, 3.0676386042195096, 0.03067638724907803, 0.3052261871568744, 0, 7400, 2, 6, 10, 0]
  - [75, 3.0676386042195096, 0.033749923332341905, 0.3064468500135411, 0, 7500, 1, 6, 10, 0]
  - [76, 3.0676386042195096, 0.030676386445332632, 0.3052261872376541, 0, 7600, 2, 6, 10, 0]
  - [77, 3.0676386042195096, 0.04887015807991028, 0.329033273681532, 0, 7700, 2, 6, 10.01, 0.01]
  - [78, 3.0676386042195096, 0.03073235909625336, 0.305220955205292, 0, 7800, 2, 6, 10, 0]
  - [79, 3.0676386042195096, 0.030760658463822085, 0.3052188692330797, 0, 7900, 1, 6, 10, 0]
  - [80, 3.0676386042195096, 0.03067645384610434, 0.3052261804643648, 0, 8000, 2, 6, 10, 0]
  - [81, 3.0676386042195096, 0.03067640945392107, 0.3052261849252914, 0, 8100, 1, 6, 10, 0]
  - [82, 3.0676386042195096, 0.03374992335166863, 0.3064468500114116, 0, 8200, 2, 6, 10, 0]
  - [83, 3.0676386042195096, 0.030689510899818778, 0.3052248961141549, 0, 8300, 1, 6, 10, 0]
  - [84, 3.0676386042195096, 0.07599103771615638, 0.45148748342840445, 0, 8400, 2, 6, 10, 0]
  - [85, 3.0676386042195096, 0.030681548316747617, 0.30522567233106157, 0, 8500, 1, 6, 10.01, 0.01]
  - [86, 3.0676386042195096, 0.030676386909322898, 0.3052261871910199, 0, 8600, 1, 6, 10, 0]
  - [87, 3.0676386042195096, 0.035206219529572744, 0.3080845114324586, 0, 8700, 1, 6, 10, 0]
  - [88, 3.0676386042195096, 0.031322417180726245, 0.30521139432489264, 0, 8800, 1, 6, 10, 0]
  - [89, 3.0676386042195096, 0.04205996450514516, 0.3244879034740369, 0, 8900, 1, 6, 10, 0]
  - [90, 3.0676386042195096, 0.040119205319745804, 0.3184322260015802, 0, 9000, 1, 6, 10, 0]
  - [91, 3.0676386042195096, 0.046918510186265944, 0.3243853505221704, 0, 9100, 1, 6, 10, 0]
  - [92, 3.0676386042195096, 0.0387748288610401, 0.314894567334762, 0, 9200, 1, 6, 10, 0]
  - [93, 3.0676386042195096, 0.030732969515133334, 0.30522101961480547, 0, 9300, 2, 6, 10, 0]
  - [94, 3.0676386042195096, 0.0565675531116319, 0.39240964739309775, 0, 9400, 3, 6, 10, 0]
  - [95, 3.0676386042195096, 0.033617245246777734, 0.3063312131812745, 0, 9500, 1, 6, 10, 0]
  - [96, 3.4175793956560203, 0.0738614800133769, 0.4621296200880008, 0, 9613, 1, 6, 10, 0]
  - [97, 3.4175793956560203, 0.06269069588095576, 0.440653563724636, 0, 9700, 2, 6, 10, 0]
  - [98, 3.4175793956560203, 0.034175812335594025, 0.3400448545521031, 0, 9800, 3, 6, 10, 0]
# checksum fnv1a64 ae04d57add6021ac
