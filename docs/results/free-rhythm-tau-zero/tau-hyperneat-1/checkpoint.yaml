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

rng: 11737300982693816499 2283957188175777097 2498133830931046531 8784560189387660146 824976122009331928 3458363607977051335 11551759243748223044 17801176771070966425 11051715468525073172 2765133173951404354 4648006284095466503 15453967666648192600 11595259211479261307 2720250535036726932 8204944151384763683 9597645573017003768 14304588291183649148 14740668250587665875 7188603969272573882 5452607711411222874 9036272978911348673 15787229846690930722 18273972199336316298 11436083819426744795 69092697621366119 1972318537589674695 14892263119378369143 14931182573255904327 3779145616632254317 15303733915168674135 9745135753183006741 9442336436374047568 13054817353055690772 13791238611735083942 9770322809448858625 18293149370478567335 77518760020735578 10924629061858406218 10829167968896896652 13205932933186575550 13838986796374755373 16580872480254431182 4672502490345223061 3762354809441105543 4736538795005378394 18090600896541782558 1562847877579645734 8897387705867208269 8898269140503319328 9343312984468274970 10163312423573624464 3315400347474269233 1377482618868076846 17980585489129138994 6938954198952666338 1816069687414893294 5325805518581656469 7832684485746664469 1974139015355444091 5313446088877307484 993170806546211489 8793435204418355405 2788640114879215056 11197028375419475187 18239653185103247497 15804157404533739986 13545570737551075575 17326157276405254779 2813146768556552753 5844509856954606946 18307437339380050514 7568771789080843397 12767385742057313011 11190274557108470142 12605724858709046600 3319716032624570900 11129182816604124904 15248206843379104029 6059209783391237812 12515061959089145381 14072072982856258856 8847331174109239537 5822515313549255398 14803482360906994251 4732303739711020806 10189398123208618089 5053573275034352300 1184322040331394759 13044262122238280164 4820711828998409301 16499569274564245927 7354751132646330063 3850397021180049234 15966902508691531931 11518586524925953904 3081592160110844794 16353422270864069449 10783939418194473162 13131033045213311197 2673518222863437694 1360776514692848461 2468670684149447558 4445970974334596103 7747633342755949015 14287023307310365501 13922344857121687946 5652930743076991467 4051975955069243277 17858575177292041875 8371387776989152432 12253637621158932643 14750714162192704393 10728628596206591731 6855245024538153081 4142085051109391179 13923148497397562604 15314101280040613268 11415162983924719238 16831060512241908670 9066702633216417497 15354361246257353711 5826346270807223019 7958286137357605025 14107770825593136331 3905507596056070731 189316999269507637 1458778800536533301 16270634792400812575 16694413973863677894 9019895158490730133 17724229518181588681 15160754945770935858 5693415003108954089 10621528338798608750 15006868225587792014 3054118100168791074 89806258728503443 4740571315891547468 1546259279238276898 15680073269738698643 13696624467467868063 4456981585300129561 3758682356147030127 3783368584529417622 5925770467198454891 17967788644248694776 2087790379308741744 2494940527997498142 8227994201470566805 17079575935096240199 6949578884676923738 7262410327110747584 3048895219240575405 16563443920833124764 13847215650589783085 14002575388674799947 12340163048951622567 18326583742638640895 14655651648146567292 9515790018572291981 18261961773409044627 9685648087205029882 13077847604359937316 5764494227677027983 10161987111363577492 14139634419295352410 6648180919266525898 9912343590970476884 7022263006619741224 9079381160651522822 5931416762493177169 2589308017540295436 173839611929106503 7739547080865055556 15032215983960024188 6619565175597722590 10016496196290688675 502388243339313657 6343224146896394079 6139928231626629377 739615053016479822 18268993932004482701 6362252455150832727 9567853259913803603 195106934333355985 16570590725312582630 17194894984010346888 7078156530870123731 12800430332413879004 9211373619671819904 11783129676093198857 5877325152795632629 4924456053250673257 15657364185869146821 11883929009773603735 13396434518010148920 8094641115833062951 6097254039671343294 3834491123817454290 10101449144658890404 5788730246690308022 17042592281249680848 11234551820470443750 7755453178096112744 10083229667096233897 13182818055681127378 4114795170391234263 9229968521178916752 15310113242886694405 9297519559285006801 17382237303715011815 11040874997459864222 1988925261960007571 8905171165801620390 5468436793675465653 7511765296617346652 4644016830713304391 6683129811281769770 15110642436512248158 9226011069806952315 17412963313654583356 16687017088016626863 18081663730390106133 6108836607867964058 13453390282557250397 17416905289659684525 5711944124656548269 12327661091941767167 13016663634589597224 6273025725820004506 9822752614059224319 5362230960670013583 8462698652401277698 12757381558891625904 5885497350092009146 14050320194620366497 8520038501927175416 5023263351031339995 13658831008746460104 10567552786588548220 7290988672481749835 8230190069326403665 1244293197743835701 12460688872688184914 5081195433981431023 2543469039911726507 2813588987878414484 17307508741534351729 12603459145348281610 16480592494744480509 5686907792117635834 10983986124552855974 3826730373057450360 4722180688363751926 14176642881310606740 15557579338612302858 7470565022970899392 15735753188649600779 12054059385264744071 18335125162712615300 6155912769512805811 8566366962183706225 12839655959663059607 15443318781564153928 16814185023087556243 700082386858532996 12349905503518804313 7132341705109554628 17359316498271667250 7441785857402658177 339379274026078836 14385136400521793564 11565864659875082553 1466003272966179904 4621633342984361333 4465846482458671846 16886178573822860418 12992804593358577432 8087764328997609359 14176067575436458990 11653452914257224511 6779386026546793891 9030680270636966205 6307476449806423700 3227429186168439021 2425315860172447005 4361243746966662367 3779997925185927366 12783787629822835781 2405713991722983741 6777886220821435851 11733785111958077506 5646745118681605422 17220028947647851345 1387121746020830813 11519644279960578973 2009219053112923054 8217863285069945230 10399903642950606790 10500838235961333816 12018754355647167487 4243514403581609635 15836962737445616292 14531440661016684125 6494552168782978164 2777856326710916495 2059520632324122570 16810365557556807614 9463397413350290022 2527356397940167962 18173029983364645140 3323856029994177787 186
next_genome_id: 10100
next_species_id: 150
threshold: 6
innovations:
  next_node: 12
  next_innovation: 26
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 11, 24], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 9, 20], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 10, 22], [9, 7, 21], [10, 8, 23], [11, 6, 25]]
  splits: [[0, 6, 11], [1, 7, 9], [4, 8, 10]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6006494683795431, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1435690548586666, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1780357080412378, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09144357854388652, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5573342724055634, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.12862899239923076, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.564799783366237, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10392093670483032, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0661064913569676, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.878939643657088, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8214244661955914, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.0975828443729524, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.294133432226012, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4268724782530073, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.689314441047784, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2679554912726547, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.263553773801676, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.125351570383618, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8740286392799608, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5373320924401105, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.09094285056448215, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1435690548586666, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2814766808278142, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09144357854388652, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8256997066068457, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.13792351142491424, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7588701584418079, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2798082676049704, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.162738687273425, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5586555954182455, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.128695020501008, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.0975828443729524, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.5858307988737192, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.24999440263846662, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.689314441047784, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2679554912726547, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9744385263201742, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.869804169563122, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8740286392799608, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5373320924401105, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0528370220479357, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1671056672737994, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3982097159235123, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4152849523159271, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5573342724055634, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.12862899239923076, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.564799783366237, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10392093670483032, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1483262919921577, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.878939643657088, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.9411995193552187, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8299716764698908, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.6580755995166316, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4268724782530073, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1781779944786968, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.078689565328599, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.263553773801676, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.125351570383618, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8740286392799608, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5373320924401105, enabled: true}
  - id: 10003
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
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6006494683795431, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9362566126265381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5550375180355835, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2604914032143646, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.266617946001374, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.13792351142491424, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7588701584418079, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5716316104442605, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9616828525138194, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.504728538209186, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2195499123797371, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.0975828443729524, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.5858307988737192, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8663684765902426, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.689314441047784, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8602942752091673, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5381859465884804, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.869804169563122, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8740286392799608, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.29063504114537, enabled: true}
  - id: 10004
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
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.09094285056448215, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.618343073462486, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0881797669019075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09144357854388652, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8256997066068457, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7628210182148218, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.43278529955478995, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10392093670483032, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0661064913569676, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5294082067044323, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7978561823014062, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7064936247615052, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.5858307988737192, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8663684765902426, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.689314441047784, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2679554912726547, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5381859465884804, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.125351570383618, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8740286392799608, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0627647969564489, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3317719685929807, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1435690548586666, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1780357080412378, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09144357854388652, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8256997066068457, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.12862899239923076, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7588701584418079, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10392093670483032, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0661064913569676, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.878939643657088, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1758895422364986, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9568842124889223, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.271529325352015, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9091852226115562, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.689314441047784, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.317404837980836, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5381859465884804, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2918092868062958, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8740286392799608, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7918112348267137, enabled: true}
  - id: 10006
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
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.30827731133486796, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4376941297326689, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5550375180355835, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.47473601978201074, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2365664446741, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2090404696535453, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7588701584418079, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.13170165116034438, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2430739790780343, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5586555954182455, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7058459265357069, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09802453082301489, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.954768496602824, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3072838133224893, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.689314441047784, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8602942752091673, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6770827233539185, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.668543213697495, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8740286392799608, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4091855436096272, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.30827731133486796, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9315155703667843, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3412197040979974, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.19482464292380353, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7095734119014578, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.13792351142491424, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7588701584418079, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1881766353815979, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2430739790780343, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.878939643657088, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8214244661955914, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6465988226150583, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.442969995309671, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4332688469534283, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.689314441047784, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.6951352812326856, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6770827233539185, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.0706576154083725, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8740286392799608, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0589212567614485, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6006494683795431, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3848389816551514, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5550375180355835, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2604914032143646, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8256997066068457, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.13792351142491424, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7588701584418079, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5049018748485937, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9576649996652383, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5586555954182455, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2195499123797371, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.0975828443729524, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.129754444811298, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8663684765902426, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.689314441047784, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.1971495456718357, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6649789672609747, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.2595892775164113, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8740286392799608, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.29063504114537, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6006494683795431, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1435690548586666, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1780357080412378, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09144357854388652, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.159723023037334, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.12862899239923076, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.564799783366237, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10392093670483032, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8858323437952422, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.878939643657088, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8214244661955914, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.0975828443729524, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.326994052602312, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4268724782530073, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.689314441047784, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2679554912726547, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.263553773801676, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6209552877660032, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.814938556819171, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5373320924401105, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.30827731133486796, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3918352097098947, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1780357080412378, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2604914032143646, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8256997066068457, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.004053970522547051, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7588701584418079, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10392093670483032, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7902221011353985, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.878939643657088, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1758895422364986, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.0975828443729524, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.5858307988737192, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4268724782530073, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.689314441047784, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.7141381064015873, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.13441275192053626, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.125351570383618, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8740286392799608, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5373320924401105, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.30827731133486796, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9964240137926759, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1796241107024015, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2604914032143646, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5573342724055634, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.13792351142491424, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7588701584418079, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10392093670483032, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9616828525138194, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.878939643657088, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2195499123797371, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.020917652396497385, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9978145136386218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8663684765902426, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4535426693710336, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.7141381064015873, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5381859465884804, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.2493001970389934, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8740286392799608, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4091855436096272, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.13950225135706, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5170693991740434, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5182965813384406, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1709228282765165, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.29947853121044754, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1018545465224598, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.780112328949794, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.9620223237992405, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.037963129812217, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3598166121505206, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0837089342687123, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3087858030302595, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.4128874401733857, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.957822673573121, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.058246001519651563, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.196113516323999, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.11040734753119241, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9524452507561951, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5243977673282263, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.042224015717542, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3807754526219545, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5685322962666534, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3610304928771695, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4037356532694155, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.35748652173254025, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5106174993658867, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.712106626934926, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6142099742599054, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6554633880416312, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.596000074544532, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0837089342687123, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5828805422247725, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.3069105914998196, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.9908779221834942, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.012423730481019524, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5876219991090523, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7254824281942699, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.3713193348037858, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1358688727926394, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.996316084302551, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3807754526219545, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6224102079774516, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3610304928771695, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1709228282765165, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.35748652173254025, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1018545465224598, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.712106626934926, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.9620223237992405, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6554633880416312, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3598166121505206, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0837089342687123, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3087858030302595, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.198732013993037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.957822673573121, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.012423730481019524, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7332957924521812, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.11300432942917538, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.7018337165776196, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5870742670586597, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.042224015717542, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3807754526219545, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5170693991740434, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3610304928771695, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.459284241801587, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.35748652173254025, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3558450489715227, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.30896346737585967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.9898059136453883, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6554633880416312, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7441889862830853, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.140522166122529, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7102899340268761, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.4128874401733857, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.957822673573121, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.012423730481019524, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.594214018562422, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.17035804823265113, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9524452507561951, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1358688727926394, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.042224015717542, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.13950225135706, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5685322962666534, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5182965813384406, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6625173463792882, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.35748652173254025, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20679516675587578, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.780112328949794, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.111918759115535, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.037963129812217, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7441889862830853, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0837089342687123, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2074311275027544, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.0808831803711283, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.971942224936199, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.058246001519651563, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.46224837920520123, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.11040734753119241, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.558577786422805, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7621015930966917, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.042224015717542, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6362027286702564, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5170693991740434, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5182965813384406, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.323333514815555, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2761556607299482, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1018545465224598, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.712106626934926, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.9620223237992405, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6554633880416312, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3598166121505206, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0837089342687123, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3087858030302595, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.4128874401733857, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.957822673573121, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.058246001519651563, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.196113516323999, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3233554215896863, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.7018337165776196, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1358688727926394, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.042224015717542, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6479367041321171, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5170693991740434, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5182965813384406, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.34517385877319096, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.35748652173254025, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0035956070369898008, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.076149978844562, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.9898059136453883, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6554633880416312, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3598166121505206, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0837089342687123, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.29013858338961884, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.4128874401733857, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.957822673573121, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.012423730481019524, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2475077588517722, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4078166258281658, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.3713193348037858, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7494938917555756, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.042224015717542, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.13950225135706, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5685322962666534, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5182965813384406, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1709228282765165, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.29947853121044754, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7580508508075834, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.780112328949794, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.9898059136453883, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.037963129812217, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4520019357402616, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0837089342687123, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5828805422247725, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.198732013993037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.1396563605097, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.09572502518809847, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.166459828244189, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.031034728210984408, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9524452507561951, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5243977673282263, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.042224015717542, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3807754526219545, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5685322962666534, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3610304928771695, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5472119120444466, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5381600464621722, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1547842429720997, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0216550247303706, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.05459027844657, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.80481421184838, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.596000074544532, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0837089342687123, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5828805422247725, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.198732013993037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.957822673573121, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.19217292825078008, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.594214018562422, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.031034728210984408, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.2773325408213165, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1358688727926394, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.421739378861784, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3807754526219545, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5685322962666534, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1919659214628648, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4037356532694155, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.35748652173254025, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20679516675587578, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.712106626934926, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.9898059136453883, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.42636380452026335, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9216638996923716, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0837089342687123, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9161519916464343, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.07014925001128325, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.957822673573121, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.012423730481019524, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6924875910600731, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.031034728210984408, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.7018337165776196, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1358688727926394, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.6662266247412045, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.05876401501805789, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5685322962666534, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3610304928771695, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7878542303527782, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04446492277720854, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1547842429720997, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.780112328949794, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.9620223237992405, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.037963129812217, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3598166121505206, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0837089342687123, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.489589893949684, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.198732013993037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.957822673573121, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.012423730481019524, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.594214018562422, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.11040734753119241, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.3713193348037858, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5243977673282263, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.6662266247412045, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3807754526219545, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5685322962666534, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.027386762234894446, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8203643366063786, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.29947853121044754, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1018545465224598, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.712106626934926, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.9620223237992405, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.037963129812217, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7441889862830853, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.008549324873258435, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5828805422247725, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9694558941745703, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.957822673573121, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.058246001519651563, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.17408311429774803, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.11040734753119241, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.7018337165776196, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1358688727926394, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.042224015717542, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3807754526219545, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5685322962666534, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3610304928771695, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7878542303527782, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.35748652173254025, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37272867764290063, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.712106626934926, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.7781845682139004, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6554633880416312, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7441889862830853, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0837089342687123, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.18254398923578935, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.4883139637578338, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.1120392192098603, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.10033017489427976, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.594214018562422, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.031034728210984408, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.3713193348037858, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1358688727926394, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.6662266247412045, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3807754526219545, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.05446781495924846, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5182965813384406, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1709228282765165, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.29947853121044754, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5281260370398526, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7284412439314512, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.0955269294522596, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4170515985046706, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1819092828897468, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0837089342687123, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5825891382000781, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.198732013993037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.957822673573121, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.058246001519651563, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.196113516323999, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.031034728210984408, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.3713193348037858, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1358688727926394, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.042224015717542, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.13950225135706, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3006989404815559, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5182965813384406, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.119189605955214, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.35748652173254025, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1018545465224598, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.712106626934926, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.644317436064798, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6554633880416312, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3598166121505206, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0837089342687123, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3087858030302595, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.9854964318932993, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.957822673573121, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9253109325345472, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6408974953089852, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2523290736824897, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.374249939072159, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0014311969962653, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.6662266247412045, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.13950225135706, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8461554965450083, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5182965813384406, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7878542303527782, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.35748652173254025, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1018545465224598, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.780112328949794, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07459586252868178, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6554633880416312, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.596000074544532, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0837089342687123, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3087858030302595, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.198732013993037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.957822673573121, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.058246001519651563, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.196113516323999, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.031034728210984408, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.616195286254341, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5243977673282263, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.6662266247412045, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.13950225135706, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5170693991740434, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3610304928771695, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1709228282765165, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.00993343387611, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1018545465224598, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6431758925319604, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.9898059136453883, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6554633880416312, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5280515819849875, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0837089342687123, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3087858030302595, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.198732013993037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.0990522161833645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.012423730481019524, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.196113516323999, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.11040734753119241, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9524452507561951, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9864909689364376, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.042224015717542, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3807754526219545, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5685322962666534, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3610304928771695, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7878542303527782, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2364690201416288, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20679516675587578, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.712106626934926, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.7347788731685148, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6554633880416312, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7441889862830853, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6356586509274001, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5828805422247725, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.198732013993037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6976438416567654, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.012423730481019524, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.594214018562422, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.07757467117509528, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.3713193348037858, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1358688727926394, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.6662266247412045, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.08922756593887526, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5685322962666534, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5182965813384406, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9601398109634733, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.29947853121044754, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1018545465224598, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.712106626934926, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.604040453884066, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6554633880416312, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4988416084939093, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0837089342687123, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5828805422247725, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.198732013993037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.957822673573121, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.012423730481019524, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.196113516323999, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.44261752875134913, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9524452507561951, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8777367419545596, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.042224015717542, enabled: true}
  - id: 10031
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
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.13950225135706, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5170693991740434, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5182965813384406, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.05206385964377962, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.29947853121044754, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1018545465224598, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.780112328949794, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.1689890480979632, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.037963129812217, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3598166121505206, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0837089342687123, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3406849503185193, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.4128874401733857, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1882449825191697, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10272563380987837, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.196113516323999, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.11040734753119241, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9524452507561951, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5243977673282263, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.40688641533669, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2637046190475214, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.05125979873123315, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5693423936021824, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.015129067004101548, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.7678897964821694, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6834491537129375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9060701464086454, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.12617879967006806, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08232129710701652, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.539994178694142, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5782625503641465, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6956965549134785, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.6099426962327594, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.6233567190714626, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9893647839399651, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.106677000325684, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8098011678488946, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.24773137371570875, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.02270323573609867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9361984320931085, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.42260929269922853, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5226910210694797, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3095664136594656, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.015129067004101548, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.7678897964821694, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6834491537129375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.195168952234371, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06630756862639807, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.16512716899300312, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.5928192925241933, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.32540256496095044, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6956965549134785, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.545595074773391, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.6233567190714626, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9528914407882999, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.441298302630369, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4791057151450784, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3760448453610594, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5102692233881136, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6541334581144365, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7098565221850701, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.05125979873123315, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5693423936021824, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.015129067004101548, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.7678897964821694, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5359925136568781, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.234191099908805, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.026242377989213042, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08232129710701652, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.359339687498097, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5782625503641465, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6956965549134785, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.87185890746862, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.6233567190714626, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5215614327412537, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.106677000325684, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8098011678488946, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.24773137371570875, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.02270323573609867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.613489361486253, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2637046190475214, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3799194204758651, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6562393531263198, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.015129067004101548, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.7678897964821694, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3306812176884544, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8115932405322952, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16464096782635074, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08232129710701652, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.5928192925241933, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.012273806018724853, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6956965549134785, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.545595074773391, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.6233567190714626, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9528914407882999, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.106677000325684, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8098011678488946, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.24773137371570875, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.07597326607583481, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9361984320931085, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2637046190475214, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.05125979873123315, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5693423936021824, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5579996893588147, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.7678897964821694, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6834491537129375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4596597962350795, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.12617879967006806, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08232129710701652, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7108540625687123, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5782625503641465, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6956965549134785, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.6099426962327594, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.653581502587738, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9893647839399651, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.106677000325684, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8098011678488946, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5047407170464395, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.02270323573609867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9361984320931085, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2637046190475214, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7503457265805501, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5693423936021824, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6955735052245757, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.7678897964821694, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6834491537129375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9060701464086454, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8752096376208269, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.022653317294493602, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.2049890789210447, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6469785227517639, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.861768019200915, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.6099426962327594, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.6233567190714626, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9893647839399651, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.441298302630369, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4791057151450784, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6118866973151653, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6856863774063953, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9361984320931085, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2637046190475214, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5520805025629099, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3754779115185022, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.165234336514527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.14640369926078511, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6834491537129375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9060701464086454, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8752096376208269, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.42796682997821595, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.539994178694142, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7018064425592547, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6956965549134785, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.6099426962327594, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.6233567190714626, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7145223973265296, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.441298302630369, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4791057151450784, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.25391104417994104, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6856863774063953, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9361984320931085, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4856372969618452, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.39446577470263355, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.171445498075143, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.23568057466303488, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.49072959821917705, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5818709653282768, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4028260062874456, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9132586494774406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8966593797615894, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4030833764259052, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1779199852175508, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.39590964160925857, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9514397422266136, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.348605344804845, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5566002147040299, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.891079436725671, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5449380866928636, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6830037073422337, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.09980569005596762, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.27948378048051364, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8477890341727603, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6820369242138099, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.171445498075143, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.17942514889399647, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.49072959821917705, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.26509165437595605, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4644976302585617, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9132586494774406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2031675278374856, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6584042040966815, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1779199852175508, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.39590964160925857, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.1285225475935787, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.126350177636205, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5566002147040299, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.891079436725671, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5449380866928636, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4304046596698172, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.09980569005596762, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.27948378048051364, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.87951186183456, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.14700947683973864, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.171445498075143, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.23568057466303488, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.49072959821917705, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5818709653282768, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.439432872626971, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9728369504891017, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8966593797615894, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.885520830933626, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4828135135311771, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.39590964160925857, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.075283993515641, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.348605344804845, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3459200010978801, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.891079436725671, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5650733260625898, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.293710481332293, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8479578350176612, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1765159310396769, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1248486573211272, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.26695876300514776, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.171445498075143, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.23568057466303488, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9841036373869019, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1988423395857515, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4028260062874456, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9132586494774406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8966593797615894, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.885520830933626, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1779199852175508, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.39590964160925857, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9991126359779887, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.37701370534405, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3459200010978801, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.490007846833798, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6222240098407239, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.293710481332293, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6343556847949245, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.27948378048051364, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4856372969618452, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.14700947683973864, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.171445498075143, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.21796296185704156, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.49072959821917705, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5818709653282768, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4028260062874456, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9132586494774406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.48586054908692994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.816572740325794, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0135062687414103, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.39590964160925857, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9514397422266136, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.136307970808495, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3459200010978801, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.490007846833798, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6205642400657225, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8575560917188163, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.09980569005596762, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.35665567582060204, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4856372969618452, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.14700947683973864, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.171445498075143, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.21796296185704156, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.49072959821917705, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3655587730350525, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4028260062874456, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9132586494774406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8966593797615894, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5709020506117986, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0135062687414103, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4403326169282785, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9514397422266136, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.37701370534405, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3459200010978801, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.490007846833798, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6205642400657225, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.293710481332293, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.09980569005596762, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.09305555738896026, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0305995783697695, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.14700947683973864, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.171445498075143, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3184478332003327, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3946576732445806, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5818709653282768, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4028260062874456, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9132586494774406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8966593797615894, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.5508557786882733, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0135062687414103, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.039687145962421955, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9514397422266136, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.796328446540773, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3459200010978801, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.490007846833798, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6205642400657225, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.293710481332293, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.09980569005596762, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.35665567582060204, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4856372969618452, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.14700947683973864, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.171445498075143, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.23568057466303488, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.20219144708397258, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5818709653282768, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4028260062874456, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9132586494774406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8966593797615894, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.885520830933626, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1779199852175508, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.39590964160925857, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9514397422266136, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.37701370534405, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.0846374929781254, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.08278169555532, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6205642400657225, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.293710481332293, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3850331781269373, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.27948378048051364, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4117044146102558, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.14700947683973864, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.171445498075143, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.35577133143752754, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.49072959821917705, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5818709653282768, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4028260062874456, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9132586494774406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8966593797615894, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4030833764259052, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.777738626658135, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.39590964160925857, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9514397422266136, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.37701370534405, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.29083555561632846, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.469648939274329, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.910065904512191, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4186803280119342, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2591224182519084, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.35665567582060204, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4856372969618452, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.14700947683973864, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.171445498075143, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.21796296185704156, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.49072959821917705, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5818709653282768, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4028260062874456, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9132586494774406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8966593797615894, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.885520830933626, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0135062687414103, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.39590964160925857, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9514397422266136, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 5.588573294848916, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3459200010978801, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6615776107630844, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6205642400657225, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5510230282813744, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.09980569005596762, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.35665567582060204, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9341470226118709, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7472960220039373, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.171445498075143, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.21796296185704156, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1896906550171713, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5818709653282768, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.06397693199521526, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9132586494774406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8966593797615894, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.885520830933626, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1779199852175508, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.39590964160925857, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9514397422266136, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.37701370534405, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3459200010978801, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.2905570695383974, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6205642400657225, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.293710481332293, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.09980569005596762, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.403051361132788, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4856372969618452, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7887984439116171, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.171445498075143, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1024968286394442, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.49072959821917705, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5818709653282768, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6833236264889866, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9132586494774406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8966593797615894, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.885520830933626, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0135062687414103, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4476036513568649, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9514397422266136, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.37701370534405, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3459200010978801, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.490007846833798, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3406450515937343, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.810714152145088, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.09980569005596762, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.35665567582060204, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4856372969618452, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.14700947683973864, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.171445498075143, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.21796296185704156, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2105954077144594, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5818709653282768, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4028260062874456, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9132586494774406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.09377762220838859, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.885520830933626, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0135062687414103, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.39590964160925857, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9514397422266136, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.37701370534405, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.554040115367989, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.490007846833798, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6205642400657225, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.293710481332293, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2791556774188906, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -7.546277734338247e-05, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4856372969618452, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.14700947683973864, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.171445498075143, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.23568057466303488, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.49072959821917705, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5818709653282768, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4028260062874456, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7207336028740563, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8966593797615894, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4030833764259052, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0135062687414103, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.39590964160925857, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9514397422266136, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.348605344804845, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3459200010978801, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.378136700244118, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.13124228651435765, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6830037073422337, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.09980569005596762, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.35665567582060204, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8948380489971428, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.39446577470263355, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.171445498075143, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.23568057466303488, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.49072959821917705, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5818709653282768, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4028260062874456, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5422877788708673, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.28916312263988697, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4030833764259052, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1779199852175508, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.39590964160925857, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9514397422266136, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.03605196555617, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.15533161873218393, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.891079436725671, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.910065904512191, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6830037073422337, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.09980569005596762, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.27948378048051364, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.47476969105688527, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5056542323866489, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9707011365248595, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09144357854388652, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.042312743382318, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8247123708889067, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.013739717148766095, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03702485986755924, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7124163977287754, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8568605425180265, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.689320398802705, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5325024474982134, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8933503152123903, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6300817460254793, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0804612863244096, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.9939428410171764, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8452529098055711, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4406524102060196, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8272864215028917, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5266834505707816, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.845019100191114, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.252910270654831, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3920627448233822, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4156155451745148, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.8056192888389715, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5606642527146164, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32913898079238635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5388916671657642, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.026653595955475, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8568605425180265, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8475034934577168, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6673395854635427, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8933503152123903, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6300817460254793, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.746058561145136, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.101806412507361, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8452529098055711, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.291817605247028, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8272864215028917, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.45941510426044346, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.845019100191114, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5056542323866489, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9722696510879548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4156155451745148, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.8056192888389715, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6790220966629488, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0168972421020928, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5388916671657642, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.026653595955475, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8568605425180265, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.689320398802705, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6673395854635427, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8933503152123903, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6300817460254793, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4303321867407363, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.101806412507361, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.08440707022036475, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.618407488344502, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8272864215028917, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.45941510426044346, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8359132387709927, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5056542323866489, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4955444332870171, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09144357854388652, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.042312743382318, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.29824059977688, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.013739717148766095, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5388916671657642, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7124163977287754, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5544238476823024, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.689320398802705, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5325024474982134, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.802386887779077, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6300817460254793, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0804612863244096, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8468813788175757, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.08440707022036475, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.46744233646204725, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8272864215028917, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5266834505707816, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.47476969105688527, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5056542323866489, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9707011365248595, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09144357854388652, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5559899296972459, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8247123708889067, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.013739717148766095, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2218533620960421, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7124163977287754, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8568605425180265, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.689320398802705, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16270908600604506, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8933503152123903, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6300817460254793, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8763812884064976, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.9939428410171764, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3869872233449323, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4406524102060196, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8272864215028917, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5266834505707816, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8359132387709927, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5056542323866489, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4955444332870171, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.41228212449062407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.159867690905612, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9534363912046591, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0168972421020928, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8757279202479181, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1676226809703665, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9289887168766069, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.689320398802705, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4080854028446985, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.802386887779077, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.105371540663198, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6086231245728819, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.49440885445116645, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.08440707022036475, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.35127939440215505, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5224361543333054, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.45941510426044346, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.845019100191114, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5056542323866489, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4955444332870171, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4156155451745148, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.8056192888389715, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.943972829622161, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0168972421020928, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.24604119258017315, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.800691292620843, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1176411646493363, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.076894519384336, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4080854028446985, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.802386887779077, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.105371540663198, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6086231245728819, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.49440885445116645, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8452529098055711, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.914986559584468, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8272864215028917, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.45941510426044346, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0941329249589926, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5056542323866489, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4955444332870171, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09144357854388652, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.159867690905612, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.943972829622161, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5969336487175794, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5388916671657642, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.800691292620843, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5544238476823024, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7688466715075041, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4080854028446985, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.802386887779077, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4421164682780856, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6086231245728819, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.18958582160154425, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.08440707022036475, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.46744233646204725, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.44935718563464766, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.024884265606375078, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.47476969105688527, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5056542323866489, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3920627448233822, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09144357854388652, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.8056192888389715, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8247123708889067, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.013739717148766095, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03702485986755924, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.026653595955475, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8568605425180265, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8475034934577168, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.50840949243804, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8933503152123903, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6300817460254793, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.746058561145136, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.6919493516147535, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.178519732692684, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4406524102060196, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8272864215028917, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.45941510426044346, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.845019100191114, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.252910270654831, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3920627448233822, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4156155451745148, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.223745115261783, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.943972829622161, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32913898079238635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5388916671657642, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0324453605814092, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8568605425180265, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.733094355824975, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6673395854635427, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8933503152123903, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6300817460254793, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.746058561145136, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.101806412507361, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8452529098055711, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.291817605247028, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0624605654151955, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.041365345105773, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.845019100191114, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0740784456054242, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4955444332870171, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09144357854388652, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.8056192888389715, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.943972829622161, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7893183434599539, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.18717475126376465, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0499791656510729, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8568605425180265, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8475034934577168, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9348950114350206, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8933503152123903, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.105371540663198, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6086231245728819, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.101806412507361, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.08440707022036475, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.46744233646204725, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8544855034501778, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.45941510426044346, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.845019100191114, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.252910270654831, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3920627448233822, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4156155451745148, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.564619886440751, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.952609783524025, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32913898079238635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1557052865100625, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0650669537684423, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8568605425180265, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8475034934577168, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6673395854635427, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8933503152123903, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6300817460254793, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.746058561145136, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.101806412507361, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.32846840899464724, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.291817605247028, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8272864215028917, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.45941510426044346, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.47476969105688527, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5056542323866489, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9403361863922408, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.26562758335620007, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.042312743382318, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9553630355276503, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.013739717148766095, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03702485986755924, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7124163977287754, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8568605425180265, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.689320398802705, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.11551250733287022, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8808348151355312, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6300817460254793, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.680295966023427, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.3683110077913083, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8452529098055711, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4406524102060196, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8272864215028917, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5266834505707816, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.845019100191114, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.252910270654831, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3920627448233822, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4156155451745148, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.8056192888389715, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6410388104073123, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32913898079238635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5388916671657642, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5605226585956924, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8568605425180265, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8475034934577168, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6673395854635427, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8139886228684772, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5440412473007672, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.746058561145136, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.101806412507361, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2911101242104499, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8875314347901502, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8272864215028917, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4808033459257946, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.858886123083168, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6981827987028415, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.276635542453064, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6006723952575705, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5381339518360089, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5841065566230335, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4877396512298498, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.468086741745207, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18945445859945656, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.09873135549395984, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2820246961391486, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5435709599984442, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7568653727341211, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.1322620836313453, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.04907688804074012, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.1144435143090288, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.005746440065150071, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.825874601629491, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.816712268920603, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2604654328719853, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.858886123083168, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6981827987028415, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.276635542453064, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6006723952575705, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8598060252827524, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5841065566230335, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6056568808791616, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.468086741745207, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18945445859945656, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.37981092549423645, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2820246961391486, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5435709599984442, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7568653727341211, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.1322620836313453, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.04907688804074012, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.1144435143090288, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.005746440065150071, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.825874601629491, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.816712268920603, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.441622364588119, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.858886123083168, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6981827987028415, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.276635542453064, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6006723952575705, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4275180429700317, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5841065566230335, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4877396512298498, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.468086741745207, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18945445859945656, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.09873135549395984, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2820246961391486, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2654933452911449, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7568653727341211, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.1322620836313453, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.04907688804074012, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.1144435143090288, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.005746440065150071, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.825874601629491, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.816712268920603, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2604654328719853, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.858886123083168, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6981827987028415, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.254181908565888, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3905681698532254, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5381339518360089, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5841065566230335, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4877396512298498, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.468086741745207, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.13461629383368903, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.09873135549395984, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2820246961391486, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5435709599984442, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7568653727341211, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.2936388507876537, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.04907688804074012, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.1144435143090288, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.0887529169939707, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.825874601629491, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.816712268920603, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5443279760779198, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1715754670232923, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6981827987028415, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.329911330834026, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1655409012721898, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5381339518360089, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5841065566230335, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.006267421663354145, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.1528019060422676, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18945445859945656, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7056649574666265, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2820246961391486, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.719490976732158, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7568653727341211, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.5123324295971887, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5743113271343556, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4123555756447632, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.005746440065150071, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.825874601629491, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.25979268832307456, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.148035551964358, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.858886123083168, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6981827987028415, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.276635542453064, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6006723952575705, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8220638189527136, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5841065566230335, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4877396512298498, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.468086741745207, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18945445859945656, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.37692822517557345, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7490651856651886, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5435709599984442, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7568653727341211, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.576242384517893, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.04907688804074012, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4123555756447632, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.005746440065150071, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5790586932272679, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8587548502588447, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.4061148221534228, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.711651772938854, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6981827987028415, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.329911330834026, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6006723952575705, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5381339518360089, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5841065566230335, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6056568808791616, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.468086741745207, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.16614115428066947, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.09873135549395984, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2820246961391486, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5435709599984442, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4142519659027242, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.1322620836313453, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.04907688804074012, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.6957110599393084, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.005746440065150071, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.452894275913893, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.816712268920603, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2604654328719853, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.858886123083168, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.652289691839187, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.329911330834026, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6006723952575705, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5381339518360089, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5841065566230335, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6056568808791616, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.468086741745207, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.39436507815918487, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.09873135549395984, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.10983459247454158, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.719490976732158, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9086221287583389, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.1322620836313453, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.04907688804074012, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.19645456234380343, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2679991878611102, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0327369602708205, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.816712268920603, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.0825969764120527, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.858886123083168, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5131663600731501, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6569693064969755, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5006065836409326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5381339518360089, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.164885559529919, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3463062048142691, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7259492749787437, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.16614115428066947, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.12591023397213214, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2820246961391486, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5435709599984442, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4142519659027242, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.1322620836313453, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6821521391093581, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.8566203526823832, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4784719821268205, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.825874601629491, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.16930032277932117, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2604654328719853, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3941682091167755, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6981827987028415, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.329911330834026, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6006723952575705, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5381339518360089, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5841065566230335, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32090108755320995, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.468086741745207, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18945445859945656, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.14386059362372103, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.44649899214688515, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5055849927924525, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7004770957106701, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.8450204849686322, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.04907688804074012, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9892558396675248, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.005746440065150071, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.825874601629491, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.816712268920603, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.4061148221534228, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.858886123083168, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6981827987028415, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0217250205655213, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6006723952575705, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19166989512267724, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.164885559529919, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6056568808791616, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.468086741745207, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18945445859945656, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.09873135549395984, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2820246961391486, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.012132181329093439, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.199772335938168, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.1322620836313453, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5261444549047636, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.394471507080196, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.26837548511653325, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6201291077333956, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4687294893766296, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.4061148221534228, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.858886123083168, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6981827987028415, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7440980783524964, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6006723952575705, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5381339518360089, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5841065566230335, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6056568808791616, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.468086741745207, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18945445859945656, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.09873135549395984, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2820246961391486, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.719490976732158, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7568653727341211, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1627750170912914, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.04907688804074012, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4123555756447632, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.005746440065150071, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.825874601629491, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.816712268920603, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.4061148221534228, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.858886123083168, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16744597171865894, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.329911330834026, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6006723952575705, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5381339518360089, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5841065566230335, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1385770333562925, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3921983955792587, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5045133448396134, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3543674789916086, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8877536523589928, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.719490976732158, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7568653727341211, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.1322620836313453, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.08824046209667911, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8985956089634952, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6371671907495429, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.825874601629491, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.816712268920603, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.4061148221534228, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5964699674135647, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6981827987028415, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.276635542453064, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6006723952575705, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5381339518360089, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.164885559529919, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4877396512298498, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7259492749787437, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.16614115428066947, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3277636080949606, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.642808537657409, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5435709599984442, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4142519659027242, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.1322620836313453, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.04907688804074012, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.1144435143090288, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.21875894422672904, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.825874601629491, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.2559174103289097, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2604654328719853, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.858886123083168, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.846233245077479, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5468181475620515, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6006723952575705, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5381339518360089, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.164885559529919, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4877396512298498, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7259492749787437, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.16614115428066947, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.09873135549395984, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2820246961391486, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5435709599984442, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4142519659027242, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.1322620836313453, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.04907688804074012, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.1144435143090288, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.21875894422672904, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.825874601629491, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.816712268920603, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2604654328719853, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.261450957021763, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.43794724897478554, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2654714953444475, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7837305354948616, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2681601125869597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5011337549959851, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3307663634433167, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7527203811864096, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.37142852028994655, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9836634536504336, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0837089342687123, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.023923228763319537, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7113126347288676, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.195427231680158, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.12711906415993732, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2616838074327035, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6641037618800367, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5010139290480938, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.693113455721032, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.3653922159215233, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07369144568026431, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.43794724897478554, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2654714953444475, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7717146472824973, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2681601125869597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6444020355286417, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3307663634433167, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7527203811864096, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.37142852028994655, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9836634536504336, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6671988912033374, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.023923228763319537, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7113126347288676, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.195427231680158, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.12711906415993732, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2616838074327035, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6641037618800367, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5010139290480938, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.693113455721032, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.3653922159215233, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5050175629072466, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5965041456276193, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1859308669486501, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7837305354948616, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5065743573408654, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5011337549959851, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6936931146253271, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.01653407599003, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.37142852028994655, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9836634536504336, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8153823372237196, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.023923228763319537, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.208998155901237, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.2825520590974873, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.05211719007163709, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9578899597607435, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5851787813263098, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5010139290480938, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.353499009454435, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.6072986572713654, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9780811762436299, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.496718244112358, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1859308669486501, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.34129647203058683, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2681601125869597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5011337549959851, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1206476597605273, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.460682538190768, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.701041115505595, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9836634536504336, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0837089342687123, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09132613214512376, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7113126347288676, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.2825520590974873, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.05211719007163709, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.306068834004497, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.2223463587060075, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.28922777060938787, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.693113455721032, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.6072986572713654, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18841183753402896, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8072023863268769, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0004287478275007417, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7837305354948616, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2681601125869597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5011337549959851, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5034360553859103, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.628797264024706, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8900579289146373, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9836634536504336, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9298983798192977, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.43718048872222903, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.4939228285505264, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.310485729071846, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.05211719007163709, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.716825277433943, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.932471958745623, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5010139290480938, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.773882016446629, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.4244158791275665, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7156593417372783, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8072023863268769, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.13675155286663782, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2375079209666022, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.561320405721495, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5234311738899234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5066614039948267, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.628797264024706, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1827839165113373, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9836634536504336, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0837089342687123, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.023923228763319537, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1963305676089941, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.381853422592879, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6997523060519387, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2729570313627425, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.395472200879453, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5010139290480938, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.9078473182432747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7183840137795547, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18914071165943885, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4310086772821872, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.13675155286663782, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7837305354948616, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2681601125869597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5011337549959851, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3307663634433167, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7527203811864096, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.875842706268679, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1601838136573908, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0837089342687123, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.023923228763319537, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7113126347288676, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.195427231680158, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.12711906415993732, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.385994765333383, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.2223463587060075, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5010139290480938, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.388279087496206, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.3653922159215233, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1492394129845374, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5965041456276193, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8848070774018759, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7837305354948616, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2681601125869597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5011337549959851, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7708528688320151, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.460682538190768, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.875842706268679, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9836634536504336, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3431418369385693, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.023923228763319537, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.0708687328102076, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.267945068779043, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.12711906415993732, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2616838074327035, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6641037618800367, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5010139290480938, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.6668131035945524, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.4244158791275665, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.261450957021763, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.43794724897478554, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2654714953444475, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7837305354948616, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2681601125869597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8570099968978779, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1206476597605273, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.2181692106069475, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9846077121533906, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9836634536504336, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0837089342687123, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.023923228763319537, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7113126347288676, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.195427231680158, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.12711906415993732, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2616838074327035, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.2223463587060075, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5010139290480938, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.693113455721032, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.4244158791275665, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18841183753402896, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3209104978074353, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0004287478275007417, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7837305354948616, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2208575814542226, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5011337549959851, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4742684268036519, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.628797264024706, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.36224577769513744, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6516835251056636, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9298983798192977, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.023923228763319537, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7673781006572467, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.2825520590974873, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.12711906415993732, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.716825277433943, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.2223463587060075, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5010139290480938, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.693113455721032, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.4244158791275665, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.261450957021763, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.43794724897478554, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3727260532224106, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7837305354948616, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2681601125869597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5011337549959851, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3307663634433167, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.9293996573195273, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9745089305982567, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9836634536504336, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9763811472760607, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.023923228763319537, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7113126347288676, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.195427231680158, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.12711906415993732, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7921083959941115, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3278719696199417, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5010139290480938, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.693113455721032, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8610374556781522, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.261450957021763, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5318790668448877, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.13675155286663782, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7837305354948616, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21059624752821393, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3606809485425634, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1206476597605273, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.460682538190768, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8882800287416244, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3830969127560397, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8837760949304617, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7004598622959551, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7113126347288676, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.8942836387835804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.05211719007163709, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.306068834004497, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6641037618800367, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5010139290480938, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.693113455721032, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.4244158791275665, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.17358579559776616, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5965041456276193, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0004287478275007417, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7837305354948616, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6952266456671956, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5011337549959851, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5066614039948267, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.628797264024706, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.37142852028994655, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9836634536504336, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9298983798192977, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.023923228763319537, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7673781006572467, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.2825520590974873, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.05211719007163709, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2616838074327035, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6641037618800367, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5010139290480938, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.693113455721032, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.308435101161272, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.261450957021763, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8072023863268769, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.028191415102483356, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2375079209666022, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2208575814542226, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5011337549959851, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5066614039948267, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.460682538190768, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7215901263999047, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9836634536504336, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1772118414086303, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.03143699243895237, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5178737257308157, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.2825520590974873, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.12711906415993732, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.106098339178439, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.2223463587060075, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5010139290480938, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.693113455721032, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.2520280135119637, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8862973345577787, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.14103555013168717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.852145878104345, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.23568057466303488, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20689110440569658, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.49113581497557735, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2231125614436269, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.56565966179286, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8966593797615894, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4030833764259052, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6235777615038758, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8411510395231355, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.20305516461043238, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3772998575567899, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2060664311894379, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5535689847220375, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5449380866928636, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3357393529808936, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8370852338660046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.14231341626534394, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8862973345577787, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.14103555013168717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.164818599874497, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.168052387971323, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.49072959821917705, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.49113581497557735, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2231125614436269, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.56565966179286, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8966593797615894, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4030833764259052, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6235777615038758, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.811749092624952, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.20305516461043238, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3772998575567899, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9244781172132508, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5535689847220375, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5449380866928636, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3357393529808936, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8370852338660046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8020685053199512, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8862973345577787, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.38731344399170997, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.219091974327614, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.23568057466303488, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3730738842890171, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.49113581497557735, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2231125614436269, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.56565966179286, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8966593797615894, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4030833764259052, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.14920012271173333, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9074281301412795, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.20305516461043238, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3485224601980415, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9244781172132508, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5535689847220375, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9763749454819741, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9536444485545497, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8370852338660046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.27948378048051364, enabled: true}
species:
  - id: 71
    best_fitness: 5.453709618162403
    last_improved: 87
    created: 47
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011]
    representative:
      id: 9904
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.6006494683795431, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.4024294016163483, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.5550375180355835, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.5725164181473077, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.6072043816704933, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.13792351142491424, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.7588701584418079, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.3400674978095002, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.1807692574262012, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 4.439984472483927, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.6991088282758384, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.0975828443729524, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -2.5858307988737192, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.8394422131972011, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.689314441047784, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.8602942752091673, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.5381859465884804, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -2.125351570383618, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.8740286392799608, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.4091855436096272, enabled: true}
  - id: 117
    best_fitness: 5.700674809980902
    last_improved: 99
    created: 76
    members: [10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031]
    representative:
      id: 9926
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.3807754526219545, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.5685322962666534, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.3610304928771695, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.4037356532694155, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.35748652173254025, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.20679516675587578, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.712106626934926, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -3.9898059136453883, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.6554633880416312, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.7441889862830853, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.0837089342687123, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.5828805422247725, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -2.198732013993037, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.957822673573121, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.012423730481019524, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.594214018562422, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.031034728210984408, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 3.7018337165776196, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.1358688727926394, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.6662266247412045, enabled: true}
  - id: 123
    best_fitness: 10
    last_improved: 91
    created: 79
    members: [10032, 10033, 10034, 10035, 10036, 10037, 10038]
    representative:
      id: 9938
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.2637046190475214, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.7503457265805501, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.7242417681705576, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.05227615977341814, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 3.7678897964821694, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.6834491537129375, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 2.3798707714466794, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.12617879967006806, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.30086385456057413, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.6620876633058737, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.5782625503641465, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.3651304747426407, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.62634918164236, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 3.6233567190714626, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.9893647839399651, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 2.441298302630369, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.9785069268616546, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.5062671191538919, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.5896203513066387, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.4577316049253022, enabled: true}
  - id: 129
    best_fitness: 1.6898265817498626
    last_improved: 86
    created: 86
    members: [10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053]
    representative:
      id: 9951
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.4856372969618452, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.19634411355966153, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -3.171445498075143, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.21796296185704156, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.12800947040959398, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.5818709653282768, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.5789438368185267, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.4126748883998983, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.8966593797615894, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.4030833764259052, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.6895690973245099, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.39590964160925857, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.9514397422266136, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 4.753375100570846, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.5323148302179981, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.3780971315364838, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.5449380866928636, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.9173144172832255, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.09980569005596762, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.27948378048051364, enabled: true}
  - id: 133
    best_fitness: 3.490386840807064
    last_improved: 95
    created: 88
    members: [10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067]
    representative:
      id: 9964
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.1101022876879647, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.5056542323866489, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.3920627448233822, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.09144357854388652, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 3.8056192888389715, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.943972829622161, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.013739717148766095, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.5388916671657642, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.4896935607111312, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.8568605425180265, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.689320398802705, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.4080854028446985, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.5456934030148692, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.105371540663198, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.9239686635375755, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 3.101806412507361, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.8452529098055711, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.46744233646204725, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.8272864215028917, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.8627907443258027, enabled: true}
  - id: 139
    best_fitness: 3.451769772775707
    last_improved: 96
    created: 91
    members: [10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082]
    representative:
      id: 9971
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.858886123083168, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.6981827987028415, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.392880470206177, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.6006723952575705, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.5381339518360089, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.4626654056621252, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.3656540609211194, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -3.468086741745207, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.2917496133380051, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.3771394120628391, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.5090159029660132, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.5435709599984442, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.4963677341796111, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 3.2229207340995227, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.03737412191853484, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 3.1144435143090288, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.15965057869771354, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.825874601629491, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.816712268920603, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.1166815459509893, enabled: true}
  - id: 142
    best_fitness: 10
    last_improved: 94
    created: 93
    members: [10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096]
    representative:
      id: 9988
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.18841183753402896, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.8072023863268769, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.0004287478275007417, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.2375079209666022, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.2208575814542226, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.5011337549959851, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.5066614039948267, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.628797264024706, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.36224577769513744, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.9836634536504336, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.9298983798192977, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.023923228763319537, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.7673781006572467, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 3.2825520590974873, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.05211719007163709, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 2.716825277433943, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.6641037618800367, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.5010139290480938, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 2.693113455721032, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.7183840137795547, enabled: true}
  - id: 148
    best_fitness: 0.6387844198029947
    last_improved: 99
    created: 97
    members: [10097, 10098, 10099]
    representative:
      id: 9997
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.8962544128633256, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.0669891224266394, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -4.336319216818191, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.23568057466303488, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.49072959821917705, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.0011497736439693984, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.2231125614436269, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.495363071700212, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.8966593797615894, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.7632962691273627, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.0221444248824063, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.2684597585583526, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.20305516461043238, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.3772998575567899, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.03634632245655578, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.5535689847220375, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.5449380866928636, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.660201143153115, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.4152648012989463, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.27948378048051364, enabled: true}
champion:
  fitness: 10
  generation: 34
  genome:
    id: 3442
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.261450957021763, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.23443655380721373, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2654714953444475, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7837305354948616, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0495747865560787, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2714232914867343, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3307663634433167, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.12946800560074, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.37142852028994655, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9935534519254277, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0837089342687123, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.023923228763319537, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7113126347288676, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.195427231680158, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.12711906415993732, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2616838074327035, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.168407673862113, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5010139290480938, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8569938554081327, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.328737703196781, enabled: true}
history:
  - [0, 0.5805092911188289, 0.012011570383725625, 0.07885264452329482, 0, 32, 3, 6, 20, 0]
  - [1, 5.375054784696004, 0.1759059343998399, 0.7405495068014339, 0, 177, 6, 6, 20, 0]
  - [2, 5.375054784696004, 0.18672798775231259, 0.6253693864780712, 0, 200, 6, 6, 20, 0]
  - [3, 5.375054784696004, 0.19235903429976567, 0.5969940997670375, 0, 300, 4, 6, 20, 0]
  - [4, 5.375054784696004, 0.3842314630381015, 0.668979780299766, 0, 400, 5, 6, 20, 0]
  - [5, 5.375054784696004, 0.35141141082584065, 0.6419462470529419, 0, 500, 9, 6, 20, 0]
  - [6, 5.375054784696004, 0.42504447133929185, 0.8446820092494564, 0, 631, 8, 6, 20, 0]
  - [7, 5.375054784696004, 0.392340849470348, 0.7009742878430683, 0, 759, 7, 6, 20, 0]
  - [8, 5.375054784696004, 0.48285724778663386, 0.8250661766859333, 0, 800, 7, 6, 20, 0]
  - [9, 4.329493613703917, 0.416192210361534, 0.668180607704282, 0, 906, 9, 6, 20.01, 0.01]
  - [10, 4.329493613703917, 0.4735891087069372, 0.6860892239207401, 0, 1010, 9, 6, 20, 0]
  - [11, 4.329493613703917, 0.6335587534868737, 0.6984615591548435, 0, 1125, 7, 6, 20, 0]
  - [12, 2.5755946112035746, 0.5818746103584207, 0.6170471495621881, 0, 1273, 7, 6, 20, 0]
  - [13, 2.5755946112035746, 0.4719505854548451, 0.5854982325426471, 0, 1376, 6, 6, 20, 0]
  - [14, 2.5755946112035746, 0.4900514315736085, 0.5854182679392012, 0, 1440, 6, 6, 20, 0]
  - [15, 2.5755946112035746, 0.530045783026371, 0.6265813691133303, 0, 1524, 6, 6, 20, 0]
  - [16, 2.5755946112035746, 0.6101409251835057, 0.6884300122949739, 0, 1643, 6, 6, 20, 0]
  - [17, 2.5755946112035746, 0.6066616437731244, 0.6178875363677442, 0, 1710, 7, 6, 20, 0]
  - [18, 2.5755946112035746, 0.6279728544434849, 0.6673962979213967, 0, 1817, 6, 6, 20, 0]
  - [19, 2.5755946112035746, 0.4649592081457536, 0.549860611435753, 0, 1927, 3, 6, 20, 0]
  - [20, 4.527704601183544, 0.49902282157732614, 0.7119036287282929, 0, 2055, 4, 6, 20, 0]
  - [21, 4.527704601183544, 0.40521255847455234, 0.6896215314648825, 0, 2133, 4, 6, 20.01, 0.01]
  - [22, 4.527704601183544, 0.3608177673054998, 0.6582511195761481, 0, 2233, 8, 6, 20, 0]
  - [23, 4.527704601183544, 0.5303052315441369, 0.7765676537684566, 0, 2311, 9, 6, 20, 0]
  - [24, 4.527704601183544, 0.5488646354044397, 0.7674759065810336, 0, 2400, 7, 6, 20, 0]
  - [25, 4.527704601183544, 0.5349499084672256, 0.8796216634704026, 0, 2500, 7, 6, 20, 0]
  - [26, 4.527704601183544, 0.4618333994857648, 0.7414989780617083, 0, 2600, 8, 6, 20, 0]
  - [27, 4.527704601183544, 0.5985168739197575, 0.8658855579617776, 0, 2700, 7, 6, 20, 0]
  - [28, 4.57424848549439, 0.44473889682926193, 0.8095833283920915, 0, 2864, 7, 6, 20, 0]
  - [29, 5.173806438280123, 0.5168333180909067, 0.8922532716399002, 0, 2946, 7, 6, 20, 0]
  - [30, 5.173806438280123, 0.49481921266578494, 0.9030149656380386, 0, 3042, 7, 6, 20, 0]
  - [31, 5.173806438280123, 0.5478658469293461, 0.8141488998754279, 0, 3153, 8, 6, 20, 0]
  - [32, 5.173806438280123, 0.5329908980337431, 0.9252272008996862, 0, 3239, 9, 6, 20, 0]
  - [33, 5.173806438280123, 0.5750921202317759, 0.938152851532582, 0, 3342, 8, 6, 20, 0]
  - [34, 10, 0.6217160995680234, 1.2737652641970747, 0, 3442, 11, 6, 20, 0]
  - [35, 10, 0.5639319398472006, 1.2656645575434582, 0, 3508, 9, 6, 20, 0]
  - [36, 10, 0.6283098408123875, 1.4376156537818843, 0, 3600, 12, 6, 20, 0]
  - [37, 10, 0.7813845942240829, 1.2543796948881907, 0, 3700, 14, 6, 20, 0]
  - [38, 9.007049462883597, 0.6563934113493514, 1.3782463821837978, 0, 3836, 9, 6, 20, 0]
  - [39, 9.007049462883597, 0.6032736862230503, 1.3458361182444099, 0, 3900, 7, 6, 20.01, 0.01]
  - [40, 9.007049462883597, 0.8306069279740982, 1.5927942453526271, 0, 4000, 7, 6, 20, 0]
  - [41, 9.007049462883597, 0.6723613450850275, 1.3992769605330664, 0, 4100, 7, 6, 20, 0]
  - [42, 9.007049462883597, 0.786239265735573, 1.586010978591642, 0, 4200, 10, 6, 20, 0]
  - [43, 9.007049462883597, 0.679449543343548, 1.624642319214887, 0, 4300, 9, 6, 20, 0]
  - [44, 9.007049462883597, 0.6560297678148416, 1.3999978895929237, 0, 4400, 9, 6, 20, 0]
  - [45, 9.007049462883597, 0.7242493840299492, 1.4758492659635152, 0, 4500, 9, 6, 20, 0]
  - [46, 9.007049462883597, 0.7099613091380261, 1.4157362404530696, 0, 4600, 10, 6, 20, 0]
  - [47, 9.007049462883597, 0.7095914814482407, 1.4952663694910768, 0, 4700, 11, 6, 20, 0]
  - [48, 9.007049462883597, 0.6235714660580706, 1.4186756440702273, 0, 4866, 11, 6, 20, 0]
  - [49, 9.007049462883597, 0.7277281159363672, 1.5474049463926824, 0, 4900, 10, 6, 20, 0]
  - [50, 9.007049462883597, 0.7806353412584447, 1.5306620630591727, 0, 5000, 9, 6, 20, 0]
  - [51, 9.007049462883597, 0.7642206887718751, 1.5187800855718068, 0, 5100, 10, 6, 20, 0]
  - [52, 9.007049462883597, 0.6870059995774755, 1.4903859850663075, 0, 5200, 10, 6, 20, 0]
  - [53, 9.007049462883597, 0.6492080507353992, 1.4829729554482058, 0, 5300, 10, 6, 20, 0]
  - [54, 9.007049462883597, 0.7291155597077443, 1.5116975230359542, 0, 5400, 12, 6, 20, 0]
  - [55, 9.007049462883597, 0.6815025387304129, 1.483628508505157, 0, 5500, 11, 6, 20, 0]
  - [56, 9.007049462883597, 0.702919568639484, 1.3855545422541682, 0, 5600, 8, 6, 20, 0]
  - [57, 9.007049462883597, 0.7091365645223969, 1.5392609863116808, 0, 5700, 10, 6, 20, 0]
  - [58, 9.007049462883597, 0.5283057461127856, 1.2106547216426973, 0, 5800, 11, 6, 20, 0]
  - [59, 9.007049462883597, 0.6772650637862008, 1.3510805320975723, 0, 5900, 10, 6, 20, 0]
  - [60, 9.007049462883597, 0.6708229590812842, 1.2589007563144725, 0, 6000, 11, 6, 20, 0]
  - [61, 9.007049462883597, 0.6490951713037978, 1.2491428394497757, 0, 6100, 12, 6, 20, 0]
  - [62, 9.007049462883597, 0.6414361719016439, 1.2218347400550813, 0, 6200, 10, 6, 20, 0]
  - [63, 9.007049462883597, 0.8371592939803199, 1.314706029996946, 0, 6300, 13, 6, 20, 0]
  - [64, 9.007049462883597, 0.7281884942192386, 1.448912776652464, 0, 6458, 11, 6, 20, 0]
  - [65, 9.007049462883597, 0.7193620108128865, 1.4269977525055235, 0, 6567, 8, 6, 20, 0]
  - [66, 9.007049462883597, 0.779168907156795, 1.4132955725307301, 0, 6651, 11, 6, 20, 0]
  - [67, 9.007049462883597, 0.8634412237202259, 1.4955785371355834, 0, 6741, 9, 6, 20, 0]
  - [68, 9.007049462883597, 0.8243034002837291, 1.4510994974994171, 0, 6850, 12, 6, 20, 0]
  - [69, 9.007049462883597, 0.8124197640894449, 1.4351969514394998, 0, 6930, 12, 6, 20, 0]
  - [70, 9.007049462883597, 0.8119003362039809, 1.4216087510069313, 0, 7043, 11, 6, 20, 0]
  - [71, 9.007049462883597, 0.812412583303111, 1.4148661430270324, 0, 7129, 10, 6, 20, 0]
  - [72, 9.007049462883597, 0.8217422675695751, 1.4226611568820666, 0, 7240, 12, 6, 20, 0]
  - [73, 9.007049462883597, 0.8426105754120448, 1.312989743167163, 0, 7344, 10, 6, 20, 0]
  - [74, 9.007049462883597, 0.8597068677584554, 1.3065434719933307, 0, 7424, 8, 6, 20, 0]
  - [75, 9.007049462883597, 0.8776032595841038, 1.3148512108886912, 0, 7519, 8, 6, 20, 0]
  - [76, 9.007049462883597, 0.8414440486398235, 1.360662666215848, 0, 7623, 9, 6, 20, 0]
  - [77, 9.007049462883597, 0.9530759465274553, 1.3689526771596636, 0, 7722, 10, 6, 20, 0]
  - [78, 9.007049462883597, 0.8321993638523287, 1.360461315761867, 0, 7824, 14, 6, 20, 0]
  - [79, 9.007049462883597, 0.9172386360440137, 1.3717102685376463, 0, 7921, 11, 6, 20, 0]
  - [80, 9.007049462883597, 0.8512025757790483, 1.2173378997810005, 0, 8013, 11, 6, 20, 0]
  - [81, 9.007049462883597, 0.8598622136164955, 1.2219785824155043, 0, 8184, 10, 6, 20, 0]
  - [82, 9.007049462883597, 1.0204680451612145, 1.1716218160895642, 0, 8267, 9, 6, 20, 0]
  - [83, 9.007049462883597, 0.869771074087586, 1.2124780316097596, 0, 8380, 7, 6, 20.01, 0.01]
  - [84, 9.007049462883597, 0.8962928629967312, 1.2213882513669487, 0, 8465, 7, 6, 20, 0]
  - [85, 9.007049462883597, 0.8204640308138, 1.2086922030075538, 0, 8567, 6, 6, 20, 0]
  - [86, 9.007049462883597, 0.7991368268726634, 1.186616984675252, 0, 8681, 8, 6, 20, 0]
  - [87, 9.007049462883597, 0.9973131497864707, 1.3092986361272416, 0, 8749, 8, 6, 20, 0]
  - [88, 9.007049462883597, 1.0028893056460153, 1.426287627240436, 0, 8842, 7, 6, 20, 0]
  - [89, 9.007049462883597, 0.7360402502860285, 1.2531547274269321, 0, 8929, 9, 6, 20.01, 0.01]
  - [90, 9.007049462883597, 0.939126531455629, 1.265903550481081, 0, 9030, 8, 6, 20, 0]
  - [91, 10, 0.9523591407419784, 1.5656851302342403, 0, 9144, 8, 6, 20, 0]
  - [92, 10, 0.8912115871748211, 1.635796271245497, 0, 9233, 7, 6, 20, 0]
  - [93, 10, 0.8831231311222215, 1.7214621118850542, 0, 9329, 8, 6, 20, 0]
  - [94, 10, 0.9235128998529752, 1.3741302714121753, 0, 9439, 10, 6, 20, 0]
  - [95, 10, 0.832913818291828, 1.406769747609511, 0, 9568, 9, 6, 20, 0]
  - [96, 10, 1.0002995148142926, 1.442518062851955, 0, 9675, 9, 6, 20, 0]
  - [97, 10, 0.9368595346400161, 1.389075046476957, 0, 9779, 9, 6, 20, 0]
  - [98, 10, 0.811294567390509, 1.3738248134241826, 0, 9875, 9, 6, 20, 0]
  - [99, 10, 0.8508013931184715, 1.4501280592081283, 0, 9980, 9, 6, 20, 0]
# checksum e9dc66cb84869d05
