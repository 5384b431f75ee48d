taugait_checkpoint: 1
generation: 100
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

rng: 8511278046595772684 8928314554054264735 14030866306784388776 12155472049708306962 16375580837733280604 5598032269723885798 4096150194950427628 14092572067948821112 13145634968609594801 1082250566340319246 2000914486126259842 14483979329535769916 6614165800024610079 1887888504445340368 9814868092829730100 1086650153153721973 7340828160887097378 12187180088253614927 13876932739426908263 9842832452924423773 5424074287105441787 9549849156974180362 3542802858091060877 1897530771445855218 6503566703765239916 1170822057433743039 14512501922919899548 14603835220287960775 12569546489437769084 12567330067653301975 7163825588332787468 6151334681490187949 7889122968480482200 13675012866719041604 8734129675213079823 8185181169497466924 2989097094005763493 5047098881598577343 9518458569735335887 8511373503344117483 8151232608644371395 1331515867631474930 3655626413150732030 13440008090243961395 6092645164487022813 3207571886170623098 5780636891591502827 446096077955778434 9938865547216974227 4422026013615361426 5440374420878975199 17850861174496138155 17152285302043007101 9377677221622249496 1197567196823179330 10218328148533397706 9322972429003095421 3042748713519173567 15127937809448275356 581487013160160908 12273653235469462832 15347709976346441495 3517731012134554629 16671942156770027747 1766786198101020302 6139596691945131067 17739295089759614778 14749985489528263431 13729985753606930897 15396563215600252200 14810730004752676941 6693043458028809882 9806957740878779257 13501812486727201803 14254605073266364151 3049657391059599325 18156607524622302272 3822810150363066771 10966346165941399481 14504887594954252461 15918870664407542084 17974868757639491840 16026780303702742728 9530982447450828579 1071644386102077056 694969535752165894 7297445935070536876 10454004972748973051 15333250876383796698 13933005074527405832 2931575170214048114 10341050911625204558 14894984460673067494 14808475432721771265 17194519654168205947 8306927725754039607 14898152080429424565 17351714581531671803 17145346076049125074 15546340548798597956 13883127628532272346 5078723318363401103 233933844179517227 7479708677271324505 16503876135388878452 1410056301459155478 17067616047601578802 7797661806847678410 15016225388612782441 1750402430241638470 5940714810695364289 7587715808611592444 12775845513793639694 6004930345351338587 8707490282642185025 5988905379523952032 759537374038405897 8143716696030377952 7704377401232207077 5984176883199200950 12574424101510423794 4286860617440851722 13063855685353870855 1315090148104378771 11815540264844319089 15151385077024095982 128852222362906126 15053673381377854857 5641694848294188104 13490189706083465211 14227088116550864446 12262586017722417527 16499986187184678939 14470130959991600288 14505367606809770290 17380894844605382261 8599939033096686255 11449791140484140968 11945446455046848952 3993837958656443167 9412801945451001857 1953684442898322220 10088140748376089815 11679230564075571811 9077952795689901645 12495338933258388771 6148526459990610652 8080972407022133816 949442092920880282 13564290979122198911 122550770851752389 13263183392440421155 8244184899610940844 5457850493046774981 2017814610265027085 12090880260174505962 15696420884753828820 17968735117238417719 10215984628438862585 10824057873481865966 17488468367438348955 6888728435723736110 18108491963863449152 11965686326253101501 14159934295077121301 13542066592151643359 17932756719985760513 7170281454890055378 17566671573450036112 3055575611584890952 8742267444474915050 7295460536075971173 17310742583723964861 7640379689428083681 11773200091751344142 16517667340152228548 14536522266507056717 8884063274468342533 15621533280922222572 4321705257725480634 18230737374890391849 1193752832674374457 11522366379956684928 4512166054237721874 12538640541816064843 12444026544060758751 12093516413185503241 17847227466466333076 11763270730350429813 11718772739753719207 17232867596377354174 15051572668563183320 11502589482530743943 4697950601989330409 14834127999320345628 8420701234420903697 11059554158722329984 11095486420631191122 9410207732323249110 8567144278284277808 13644024637784187532 7371174051645104645 8032238881627397236 7519873231849012257 17544171295468307888 12250462416001136475 1265021904263714523 16077662732734871164 16315409263078388426 8896935234262881780 4391203756551859137 86947725289984828 9642800597284695848 6592139802333340396 3879137236236459020 2899525508383118340 14084204610049980370 11328658224537234013 16344345948494096668 839338400923615114 8480997090015397078 8905042690774176618 4871863327040680091 11619469305061159040 2525751825511834281 8840328090310231540 18152013869235393708 8689274208605610226 11703401392372140651 4239278912293394707 15020726442539811450 13869735206216471079 8479467666433098376 7514207759976192375 12047544117280599478 10323540953540563255 17692631619718916523 14509253021025457066 11389280224793102257 11773106684655552581 12697099782718588072 16779969770735762997 3685984092211185672 11094361557116744505 13122627675706738196 3763112199469947895 16673733239458637723 312841633390017912 9221818416614244269 12218349213155160565 1098929658230515480 7271576719249940595 4001447062622303455 9730286688247418019 17666965189090545625 18131402110023236970 1126276222006006483 5440781439735071060 15956961422599383859 20644709441675170 6253239371073079367 8006130045015663611 4099152954997926904 13082732702592888523 1666166342655725360 9987190714385179283 10268272415794813869 6808217114013433699 13291500865434753748 9537234980962436198 12260309657156674938 12937108322106347311 10349104458301404040 11994838332048717829 4316501520912266597 6309247018267218069 9923482082947298468 13992837918658519388 10317687433006769376 13297243561677021670 2880574195767834759 7263533654056682083 5494858223859968726 4188191298093749218 13585522403129133386 4555081842849514302 111483231952490013 7341412335379974654 6933267194656600518 16855370857647799505 14193933762466327719 17040564438944745678 3348640887673947368 204263342460529826 6966375129905090792 10499556297301573959 4766774414933969390 1156792179718342248 16519552927486818357 8379156463785746744 10376659787312394302 10882385361992384570 14280051218745446380 15301877189871934533 15694694865041702796 10754023427066018037 3066413874010856023 12465027469265227171 3789122582663479722 7214131341582871826 8806092205210410507 11421737684101373804 45
next_genome_id: 10100
next_species_id: 31
threshold: 6
innovations:
  next_node: 13
  next_innovation: 22
  connections: [[0, 5, 0], [0, 6, 5], [0, 12, 20], [1, 5, 1], [1, 6, 6], [1, 9, 14], [2, 5, 2], [2, 6, 7], [2, 7, 10], [3, 5, 3], [3, 6, 8], [3, 11, 18], [4, 5, 4], [4, 6, 9], [4, 8, 12], [4, 10, 16], [7, 6, 11], [8, 6, 13], [9, 5, 15], [10, 5, 17], [11, 5, 19], [12, 5, 21]]
  splits: [[0, 5, 12], [1, 5, 9], [2, 6, 7], [3, 5, 11], [4, 5, 10], [4, 6, 8]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.86727070816052, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4147102373930146, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.30603245716003713, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7284364339456599, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.576716588160708, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07429733657373211, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7731250197019923, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.20412106732739832, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9121738179652956, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.749327247727645, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4674503282091569, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5796001591315205, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6327476345384248, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0418521217784593, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.32749186563320287, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3052694601179461, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.25297138394861296, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2089555189138321, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3545550101020952, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3784149624558157, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0568382616914747, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5768071829660917, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9582060681557791, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5763647277355151, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6521816425302641, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7599626042141407, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.35495041805492344, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11381155602677473, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.622494470950781, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.093062390388383, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4674503282091569, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5796001591315205, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.57076008054557, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.2599522750963543, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6627296968444631, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.013926988911256238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.25297138394861296, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2089555189138321, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.860550177128581, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9571720622092758, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4180710266856702, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5903933710962013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3584725201630155, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5763647277355151, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2073404078606351, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5378604494351016, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.22659094866663973, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11381155602677473, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.622494470950781, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8371795489604552, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0568382616914747, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5768071829660917, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6327476345384248, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2196972456628029, enabled: false}
      - {innovation: 4, source: 4, target: 5, weight: -0.6521816425302641, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.33764090461921314, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.25297138394861296, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8729979731327442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.622494470950781, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.17968141523928902, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.44756777132452075, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4147102373930146, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2151226818644124, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.29292587057970076, enabled: false}
      - {innovation: 4, source: 4, target: 5, weight: 3.3882436512193688, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.03214358901429354, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.47441195878590764, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2245033785779854, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.270956404280055, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2410203808938782, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0770669359014148, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4147102373930146, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5353259600036373, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.538331584081841, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4529256924782175, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8512162666002647, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.01846209031460222, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1222211387770544, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.980287270735611, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11067468832466641, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0561142736926636, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2933084468594176, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0898283589977247, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.538331584081841, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4529256924782175, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7990465340049062, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.01846209031460222, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1222211387770544, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.980287270735611, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2805276861819288, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.874907824437654, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2933084468594176, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0898283589977247, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9049131148205998, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4254401867515638, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7990465340049062, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3676393104903837, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0301369676757672, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.622494470950781, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.67863021044658, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0568382616914747, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2933084468594176, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0110380514671933, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.633670450390573, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2073404078606351, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7599626042141407, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.0097314180869503, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11381155602677473, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.622494470950781, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.093062390388383, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4674503282091569, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5796001591315205, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7230241139809539, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5763647277355151, enabled: false}
      - {innovation: 4, source: 4, target: 5, weight: 0.32749186563320287, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1993044448741435, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.25297138394861296, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0300081844170825, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0298658265129728, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0082320994068084, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0568382616914747, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5903933710962013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9256751787924278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5763647277355151, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8031995522196459, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5915890018803123, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.22659094866663973, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0301369676757672, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7384834466187955, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.610057386937775, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3028804396064717, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5903933710962013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4898731475220143, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9936870249579561, enabled: false}
      - {innovation: 4, source: 4, target: 5, weight: 3.4529256924782175, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.03214358901429354, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.22659094866663973, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8378127498367405, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7384834466187955, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.35239685837656465, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4674503282091569, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.153797789820992, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6327476345384248, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5763647277355151, enabled: false}
      - {innovation: 4, source: 4, target: 5, weight: -0.6521816425302641, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3446387385211944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.35495041805492344, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11381155602677473, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8962945151353092, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.17968141523928902, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4674503282091569, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5796001591315205, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2993490581048637, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.12185498978596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.32749186563320287, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.25510970729582794, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.25297138394861296, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2089555189138321, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.860550177128581, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.598407934244085, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0568382616914747, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5768071829660917, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5353259600036373, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2819761566511563, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7453141902116414, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1238689072112191, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.35495041805492344, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.771196723466782, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.622494470950781, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3139444359381251, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4674503282091569, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1231947241603133, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2458630318762508, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5158300742563162, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.22543837263832534, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1993044448741435, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3397815005658276, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2089555189138321, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2335872100353125, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9571720622092758, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0019734333754252154, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.161584005636737, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7704427295197296, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5763647277355151, enabled: false}
      - {innovation: 4, source: 4, target: 5, weight: -0.8899858001233127, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7612260093441796, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.10966344373717023, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9523804065588923, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.3428920991681377, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11067468832466641, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.09889361270998565, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6733457216189283, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.367569550129286, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.843748415025922, enabled: false}
      - {innovation: 4, source: 4, target: 5, weight: -0.9246458357659635, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9798934357948756, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.25297138394861296, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0301369676757672, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0298658265129728, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0082320994068084, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0568382616914747, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.161584005636737, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7704427295197296, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5763647277355151, enabled: false}
      - {innovation: 4, source: 4, target: 5, weight: -0.8034231567492207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7612260093441796, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.495042751406967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9523804065588923, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.935091582331869, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11067468832466641, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.09607352784479539, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.964488711783208, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5874750291121545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10705398688063783, enabled: false}
      - {innovation: 4, source: 4, target: 5, weight: 2.7130519165185687, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5378604494351016, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0371138006582965, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.20270362574057005, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.46625335886187, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2410203808938782, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4674503282091569, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4061142607693093, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3739084701982454, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.161261656186013, enabled: false}
      - {innovation: 4, source: 4, target: 5, weight: 0.08341305695960366, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3446387385211944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.25297138394861296, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1529913952810429, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8962945151353092, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7779038443068308, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0568382616914747, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.26808993787260316, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8070000815819953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0418521217784593, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8031995522196459, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1464577603987044, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.0097314180869503, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2779064783788248, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9929258459133063, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.610057386937775, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.86727070816052, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3492989554674941, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7890172396321555, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0560357494261416, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.576716588160708, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5915890018803123, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14013393054799983, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0301369676757672, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.935091582331869, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.610057386937775, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7034941991215502, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6733457216189283, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5209244250207021, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.020930206720619182, enabled: false}
      - {innovation: 4, source: 4, target: 5, weight: -0.4595035367642661, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6003825422178413, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.25297138394861296, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0301369676757672, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.901518224786144, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.19790355328863202, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4674503282091569, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4147102373930146, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5353259600036373, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.538331584081841, enabled: false}
      - {innovation: 4, source: 4, target: 5, weight: 0.08341305695960366, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8512162666002647, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.25297138394861296, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.288356059381542, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6917145267641704, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11067468832466641, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5446196578810993, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2933084468594176, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2151226818644124, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10705398688063783, enabled: false}
      - {innovation: 4, source: 4, target: 5, weight: -1.4254401867515638, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9844429838059874, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.0097314180869503, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0301369676757672, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.622494470950781, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2410203808938782, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4674503282091569, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4147102373930146, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6327476345384248, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.5733460790533136, enabled: false}
      - {innovation: 4, source: 4, target: 5, weight: 3.3882436512193688, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6896444923067551, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6850819618803818, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2245033785779854, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1009717443360403, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9571720622092758, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.44756777132452075, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4147102373930146, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2151226818644124, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.241300596941064, enabled: false}
      - {innovation: 4, source: 4, target: 5, weight: 3.3882436512193688, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.03214358901429354, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.10966344373717023, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.055291676808329915, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3913831403585475, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2410203808938782, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0568382616914747, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2933084468594176, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.367569550129286, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5763647277355151, enabled: false}
      - {innovation: 4, source: 4, target: 5, weight: -1.2299273449309809, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4929947539313635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.25297138394861296, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0301369676757672, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8834833711827905, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.67863021044658, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5446196578810993, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2974255730725015, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.787936708162446, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5763647277355151, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4254401867515638, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7990465340049062, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5883520527826551, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.20412106732739832, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.739141263655766, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6171042028550784, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0037187987261967925, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.27778457873206, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6327476345384248, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.9617470900135325, enabled: false}
      - {innovation: 4, source: 4, target: 5, weight: 0.08341305695960366, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3446387385211944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3988934579457764, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9278301998199889, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8962945151353092, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.17968141523928902, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0568382616914747, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3492989554674941, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2379019899746568, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5763647277355151, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5711109180041385, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1059758945904137, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.0097314180869503, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2089555189138321, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4194748564916422, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.610057386937775, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8805340714330735, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5903933710962013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.522632475181904, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.320054195350698, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4529256924782175, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6189767291825415, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.16548407358672587, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0014409164995222, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7384834466187955, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9550049078510914, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.44756777132452075, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4147102373930146, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2151226818644124, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.024414309830607467, enabled: false}
      - {innovation: 4, source: 4, target: 5, weight: 3.3882436512193688, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.03214358901429354, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.10966344373717023, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2245033785779854, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.583109153100262, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2410203808938782, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4674503282091569, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7031046125577534, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0898283589977247, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5763647277355151, enabled: false}
      - {innovation: 4, source: 4, target: 5, weight: 0.08341305695960366, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7599626042141407, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14086901767018467, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2089555189138321, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.622494470950781, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.093062390388383, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8387657038877561, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2933084468594176, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9118104540283576, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5763647277355151, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8511326157292722, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7990465340049062, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.0097314180869503, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9706861250739217, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.084126656571992, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.093062390388383, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5119311391187793, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7308006734794792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0898283589977247, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5763647277355151, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4254401867515638, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7990465340049062, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.2118533760953127, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0301369676757672, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.622494470950781, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.093062390388383, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0568382616914747, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.023456640461818, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1803837956512138, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3556942761804767, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3560893305277266, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7599626042141407, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.20608986630092893, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.37021327971972195, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.622494470950781, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5412932111132354, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4674503282091569, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.27778457873206, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5353259600036373, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.9617470900135325, enabled: false}
      - {innovation: 4, source: 4, target: 5, weight: 0.08341305695960366, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8512162666002647, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4184170914036933, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1222211387770544, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8962945151353092, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.42188288365895055, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7034941991215502, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6733457216189283, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.367569550129286, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5763647277355151, enabled: false}
      - {innovation: 4, source: 4, target: 5, weight: -0.7238119660080137, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7612260093441796, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.495042751406967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0301369676757672, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0298658265129728, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0082320994068084, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.44756777132452075, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5903933710962013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9256751787924278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10705398688063783, enabled: false}
      - {innovation: 4, source: 4, target: 5, weight: 3.4529256924782175, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.16224974420536664, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.10966344373717023, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2245033785779854, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7384834466187955, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2410203808938782, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0568382616914747, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7983326410798774, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7025142881285584, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.5287041985964915, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0041915852244725, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7599626042141407, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.01846209031460222, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8367694892361133, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.622494470950781, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5356219808481508, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.972790802044611, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1919868935780298, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.367569550129286, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26668039395216875, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6346719861294066, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2685288888868823, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.0097314180869503, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.641996942773503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0298658265129728, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7756435864347107, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0568382616914747, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5768071829660917, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0898283589977247, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5763647277355151, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6521816425302641, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.34670533070435294, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.25297138394861296, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11381155602677473, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.622494470950781, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8269097292313143, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4674503282091569, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5796001591315205, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0680945074866721, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0418521217784593, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.32749186563320287, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1993044448741435, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.03914379020755909, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3105475399970867, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.860550177128581, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9571720622092758, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.377122989630699, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5796001591315205, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6327476345384248, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9049131148205998, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1517949908397702, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7990465340049062, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.25297138394861296, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3682696997242347, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.860550177128581, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9571720622092758, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0568382616914747, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6733457216189283, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.367569550129286, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8625243213249649, enabled: false}
      - {innovation: 4, source: 4, target: 5, weight: -0.7106641761830398, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6003825422178413, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.25297138394861296, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0301369676757672, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6950964772233488, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.610057386937775, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4674503282091569, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5903933710962013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4754356181395107, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.9617470900135325, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4529256924782175, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5378604494351016, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.27356289696998426, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0014409164995222, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7384834466187955, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.17968141523928902, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4674503282091569, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5796001591315205, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6327476345384248, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0418521217784593, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.32749186563320287, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1993044448741435, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.25297138394861296, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2089555189138321, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.860550177128581, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7736389754968781, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0568382616914747, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3492989554674941, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7890172396321555, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5763647277355151, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8031995522196459, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5915890018803123, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.0097314180869503, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0301369676757672, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.935091582331869, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5553224173343918, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.14054267734956627, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4147102373930146, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5353259600036373, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.538331584081841, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4529256924782175, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8512162666002647, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.01846209031460222, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9691814862670636, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.980287270735611, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11067468832466641, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.86727070816052, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4147102373930146, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10750862474919548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7968869563387959, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.576716588160708, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07429733657373211, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7731250197019923, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.20412106732739832, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9121738179652956, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.749327247727645, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4674503282091569, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.679514462840793, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6327476345384248, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.890469596135239, enabled: false}
      - {innovation: 4, source: 4, target: 5, weight: 0.08341305695960366, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3446387385211944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.25297138394861296, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0301369676757672, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.976893852691195, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.610057386937775, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7034941991215502, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6733457216189283, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.367569550129286, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5763647277355151, enabled: false}
      - {innovation: 4, source: 4, target: 5, weight: -0.7238119660080137, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20556948868942176, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.25297138394861296, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0301369676757672, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6785945110415192, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5379154421632555, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.46145542665644523, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.27778457873206, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6327476345384248, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.9617470900135325, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08341305695960366, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3446387385211944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.25297138394861296, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2089555189138321, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8962945151353092, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.17968141523928902, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0568382616914747, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.27778457873206, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6327476345384248, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.9617470900135325, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08341305695960366, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3446387385211944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.20608986630092893, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9575528674378022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5703722119585243, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0537852960975713, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0568382616914747, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2933084468594176, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0898283589977247, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9049131148205998, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3875160175889831, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7599626042141407, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7280655347628238, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0301369676757672, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.6838328217050895, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5503223057665299, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4674503282091569, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.27778457873206, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6327476345384248, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.9617470900135325, enabled: false}
      - {innovation: 4, source: 4, target: 5, weight: 0.9678991152693814, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5378604494351016, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.25297138394861296, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0014409164995222, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7384834466187955, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.17968141523928902, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0568382616914747, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.161584005636737, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7704427295197296, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5763647277355151, enabled: false}
      - {innovation: 4, source: 4, target: 5, weight: -1.4984245040121253, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3234964564505716, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.495042751406967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9523804065588923, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.935091582331869, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11067468832466641, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.061996312987155, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9662479608117802, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5353259600036373, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7284364339456599, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4529256924782175, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07429733657373211, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.01846209031460222, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.20412106732739832, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9121738179652956, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.749327247727645, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4674503282091569, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4458097530360907, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.664309324801625, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.153143688302566, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.454634008372161, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7092410245619956, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.25297138394861296, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9596918784317211, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5097045441941457, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2060531878625365, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4674503282091569, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4458097530360907, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5361863514481624, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9538318307497593, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.7846088878940476, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4224479256810936, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.25297138394861296, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5078904678627882, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5689326418269187, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.27796887643466545, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.22113472687454128, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5909426033259858, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8012072845768615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0613028196407264, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4432684210788542, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.05873652567382326, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1764748496689852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4754001027107879, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.27355251776196, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.6215915195989523, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4674503282091569, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4458097530360907, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6327476345384248, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.3112364437267883, enabled: false}
      - {innovation: 4, source: 4, target: 5, weight: 0.29821201445184475, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3446387385211944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.25297138394861296, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9596918784317211, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0227179340611783, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2805970462523989, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0847371519084272, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4458097530360907, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5361863514481624, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.8467728698369625, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.7846088878940476, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7975973417559505, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.25297138394861296, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9596918784317211, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7957722206414501, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.27796887643466545, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.658203075976479, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5909426033259858, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.43595905749980235, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0613028196407264, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4529256924782175, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9175544469845709, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0624117325899855, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.547265648907054, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0298658265129728, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.749327247727645, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.049753992616060616, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2639884976255917, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.655823962572933, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.283058361860402, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.002399134405998593, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.31258508168886323, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.045760350961878526, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9596918784317211, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9151485525048622, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.124135208076723, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7211269252974283, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6733457216189283, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8923561630896079, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6720104560355584, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.823344929498189, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3446387385211944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.35495041805492344, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0301369676757672, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3843442476029011, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2946132334278049, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4674503282091569, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.731687621478205, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6327476345384248, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.3112364437267883, enabled: false}
      - {innovation: 4, source: 4, target: 5, weight: 0.29821201445184475, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3446387385211944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.25297138394861296, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3064986592558677, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6560150261191531, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6302962692615907, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4674503282091569, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8090775075272367, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.655823962572933, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.104488734700352, enabled: false}
      - {innovation: 4, source: 4, target: 5, weight: 4.292957076979806, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5183182596844231, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.25297138394861296, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8541527838173062, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8458875477506349, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.124135208076723, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4674503282091569, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7748586833652984, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.34490885105267677, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.3744864247880852, enabled: false}
      - {innovation: 4, source: 4, target: 5, weight: 0.29821201445184475, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3446387385211944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36637854571176975, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.460442649385238, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9576785710659852, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.02245499475653087, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4674503282091569, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4458097530360907, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5903701307439347, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.3112364437267883, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.194636210846317, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8774216390479357, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.25297138394861296, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9596918784317211, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8450242772444421, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.27796887643466545, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4674503282091569, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7748586833652984, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.756180436416773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.7536931937443394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4529256924782175, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.31258508168886323, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.25297138394861296, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9849839291791829, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7957722206414501, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.124135208076723, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4674503282091569, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7759799549558584, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8012072845768615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.3112364437267883, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.571946273709356, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.325843761215561, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5804215130228005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2089555189138321, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8458875477506349, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10253789164577695, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7034941991215502, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.654662894349079, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.34490885105267677, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.886896956435802, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4367111522199236, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2060885168276811, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36637854571176975, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3382309382675786, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0298658265129728, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10253789164577695, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4674503282091569, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4458097530360907, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.34490885105267677, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.3112364437267883, enabled: false}
      - {innovation: 4, source: 4, target: 5, weight: 3.4529256924782175, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3446387385211944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36637854571176975, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9596918784317211, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8458875477506349, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7448240034729479, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4674503282091569, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.27778457873206, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6327476345384248, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.9498930350198784, enabled: false}
      - {innovation: 4, source: 4, target: 5, weight: 0.29821201445184475, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8435566804349319, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.25297138394861296, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0301369676757672, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5719500686110787, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.75570140914565, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5813538074529816, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4458097530360907, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.655823962572933, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.2622221766654103, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.7846088878940476, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8774216390479357, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.25297138394861296, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8919136245421742, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7957722206414501, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.27796887643466545, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4674503282091569, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4458097530360907, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.31904900236604106, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.3112364437267883, enabled: false}
      - {innovation: 4, source: 4, target: 5, weight: 2.8684265694288884, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3446387385211944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9353214473294114, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9596918784317211, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8458875477506349, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10253789164577695, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.049753992616060616, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6733457216189283, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.655823962572933, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.153143688302566, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.7846088878940476, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.31258508168886323, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.25297138394861296, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9488940181291319, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0298658265129728, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.124135208076723, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.22113472687454128, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5909426033259858, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7009019591148378, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.4327101434361778, enabled: false}
      - {innovation: 4, source: 4, target: 5, weight: 3.345328050573826, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.05873652567382326, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36637854571176975, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0744694920945221, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8135849779355706, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.27638210618988324, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4674503282091569, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7748586833652984, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14997720906010126, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.3112364437267883, enabled: false}
      - {innovation: 4, source: 4, target: 5, weight: 3.6164419850921856, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3446387385211944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11303399718405832, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9596918784317211, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8458875477506349, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.27638210618988324, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.049753992616060616, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2737514788815227, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.655823962572933, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.153143688302566, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.7846088878940476, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3446387385211944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.07803724388344951, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.611306236351218, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0298658265129728, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2946132334278049, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4674503282091569, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4458097530360907, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.04381249348332533, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9228222209796015, enabled: false}
      - {innovation: 4, source: 4, target: 5, weight: 3.4529256924782175, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8774216390479357, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.014033646244405396, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9596918784317211, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8458875477506349, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10253789164577695, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4674503282091569, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4458097530360907, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8158585919543325, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.153143688302566, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.120207141003411, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7092410245619956, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.25297138394861296, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9596918784317211, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5097045441941457, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2222414127044965, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4674503282091569, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4458097530360907, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.192724647796374, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.3112364437267883, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4266723280772413, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8774216390479357, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.25297138394861296, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9647011069236336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6359713967714851, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.27796887643466545, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4674503282091569, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8090775075272367, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5425141755265102, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.153143688302566, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.2422204388809615, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.48403717631512716, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.25297138394861296, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9596918784317211, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7957722206414501, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.124135208076723, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.22113472687454128, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5909426033259858, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8012072845768615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0613028196407264, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.345328050573826, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.15258302371403337, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0036636117767241405, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2089555189138321, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6989202316657142, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2527573898034723, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4674503282091569, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4458097530360907, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5361863514481624, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.3112364437267883, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.7846088878940476, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8774216390479357, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.25297138394861296, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9596918784317211, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7957722206414501, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.25460794343966325, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4674503282091569, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5909426033259858, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.22939024185116152, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.1169974667967564, enabled: false}
      - {innovation: 4, source: 4, target: 5, weight: 3.015429927268079, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3446387385211944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36637854571176975, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9596918784317211, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.27355251776196, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10253789164577695, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4674503282091569, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7735981031983326, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5361863514481624, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.3112364437267883, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.7846088878940476, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8774216390479357, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.25297138394861296, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9596918784317211, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7957722206414501, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.49843296491826117, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.049753992616060616, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8090775075272367, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.655823962572933, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.153143688302566, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.7846088878940476, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7292007176009034, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.25297138394861296, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6360641149801773, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7957722206414501, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.124135208076723, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4674503282091569, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9597980580215435, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.655823962572933, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.658915626803684, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.470990603184971, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0422994922131257, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.25297138394861296, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9596918784317211, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7289688069449743, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3481533122718754, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4674503282091569, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.03375176612032993, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8012072845768615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0613028196407264, enabled: false}
      - {innovation: 4, source: 4, target: 5, weight: 3.4529256924782175, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4768192695115008, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1438667819300643, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9043630316783587, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8458875477506349, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5307376060098545, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7034941991215502, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6733457216189283, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6391764278711142, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.886896956435802, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4529256924782175, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7092410245619956, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5613255812414514, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0301369676757672, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5097045441941457, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.058147599029015506, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4674503282091569, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6705971220888354, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5361863514481624, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.190817461652599, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.7846088878940476, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8480284682876176, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.25297138394861296, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4808946789401134, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7957722206414501, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.27796887643466545, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4674503282091569, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4458097530360907, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.34490885105267677, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.3112364437267883, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.454634008372161, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9263795428240662, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.25534559278079394, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9596918784317211, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8458875477506349, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10253789164577695, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4109994665706015, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4458097530360907, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.664309324801625, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.153143688302566, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.1075876107534013, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.31258508168886323, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.25297138394861296, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8541527838173062, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7957722206414501, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2060531878625365, enabled: true}
species:
  - id: 0
    best_fitness: 18.251333040194883
    last_improved: 28
    created: 0
    members: [10002, 10004, 10005, 10008, 10009, 10010, 10012, 10014, 10016, 10017, 10018, 10020, 10021, 10023, 10024, 10030, 10031, 10033, 10036, 10037, 10038, 10039, 10043, 10044, 10045, 10047, 10048, 10051, 10058, 10060]
    representative:
      id: 9984
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -3.0568382616914747, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.5768071829660917, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.0898283589977247, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.7490585408408275, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.6521816425302641, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.6831033084471358, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.35495041805492344, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.38545058206817795, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.792159396119031, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.0536826717037364, enabled: true}
  - id: 25
    best_fitness: 15.63534519398246
    last_improved: 97
    created: 93
    members: [10000, 10001, 10003, 10006, 10007, 10011, 10013, 10015, 10019, 10022, 10025, 10026, 10028, 10029, 10032, 10034, 10035, 10040, 10041, 10042, 10046, 10049, 10050, 10052, 10053, 10054, 10055, 10056, 10057, 10059, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9915
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.7034941991215502, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.2977278014176352, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.6327476345384248, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.353445162478539, enabled: false}
        - {innovation: 4, source: 4, target: 5, weight: 3.4529256924782175, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.3446387385211944, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.25297138394861296, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.8899559636368239, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.5852522609934777, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.10253789164577695, enabled: true}
  - id: 30
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10027]
    representative:
      id: 10027
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.5446196578810993, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.2933084468594176, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.2151226818644124, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.10705398688063783, enabled: false}
        - {innovation: 4, source: 4, target: 5, weight: -1.4254401867515638, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.9844429838059874, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.0097314180869503, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.0301369676757672, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.622494470950781, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.2410203808938782, enabled: true}
champion:
  fitness: 18.251333040194883
  generation: 28
  genome:
    id: 2843
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.86727070816052, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4147102373930146, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.30603245716003713, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7284364339456599, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.576716588160708, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.04250279148044761, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7731250197019923, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.20412106732739832, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9121738179652956, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.749327247727645, enabled: true}
history:
  - [0, 6.410129324869726, 0.08141143774990807, 0.6489504552284558, 0, 92, 1, 6, 10, 0]
  - [1, 9.77340400350031, 0.19390136808889938, 1.1647712542086468, 0, 125, 1, 6, 10, 0]
  - [2, 10.187135300196344, 0.3105983593633277, 1.436755227052707, 0, 295, 1, 6, 10, 0]
  - [3, 10.187135300196344, 0.567424406836541, 1.4776361889521377, 0, 300, 1, 6, 10, 0]
  - [4, 11.21792404699496, 0.9576079652593852, 1.9909480557024672, 0, 422, 1, 6, 10, 0]
  - [5, 11.21792404699496, 1.2564052579430842, 2.299112182114129, 0, 500, 1, 6, 10, 0]
  - [6, 13.598180064518989, 1.2775134506788066, 2.491000471103869, 0, 628, 1, 6, 10, 0]
  - [7, 13.598180064518989, 1.5633129451499115, 2.586207899947313, 0, 700, 1, 6, 10, 0]
  - [8, 13.598180064518989, 1.916598431494621, 2.9011494937892337, 0, 800, 1, 6, 10, 0]
  - [9, 13.598180064518989, 1.8671489864672446, 2.6680691402318755, 0, 900, 1, 6, 10, 0]
  - [10, 13.598180064518989, 1.7476894262402687, 2.6861252420790125, 0, 1000, 2, 6, 10.01, 0.01]
  - [11, 13.598180064518989, 1.4213058673659993, 2.427465721279603, 0, 1100, 1, 6, 10, 0]
  - [12, 13.598180064518989, 1.8306547567603046, 2.8435294682466767, 0, 1200, 1, 6, 10, 0]
  - [13, 13.598180064518989, 2.010796998788714, 3.23794396511524, 0, 1300, 1, 6, 10, 0]
  - [14, 13.874513465363133, 1.7366779323189547, 2.868972570314772, 0, 1439, 2, 6, 10, 0]
  - [15, 13.874513465363133, 1.9401622356641903, 2.7294977393431057, 0, 1500, 2, 6, 10, 0]
  - [16, 13.874513465363133, 2.366514431767758, 2.961056049976368, 0, 1600, 1, 6, 10, 0]
  - [17, 13.874513465363133, 2.052466153678169, 2.8339403651155437, 0, 1700, 2, 6, 10, 0]
  - [18, 13.874513465363133, 2.441482227426056, 3.0675852473007943, 0, 1800, 1, 6, 10, 0]
  - [19, 13.874513465363133, 2.1197804444707633, 2.7223364473356413, 0, 1900, 1, 6, 10, 0]
  - [20, 13.874513465363133, 2.125371558374237, 2.8937447294930285, 0, 2000, 1, 6, 10, 0]
  - [21, 13.874513465363133, 2.348738843501167, 2.9313780147566524, 0, 2100, 1, 6, 10, 0]
  - [22, 13.874513465363133, 2.8958739055860603, 3.1272032328429225, 0, 2200, 1, 6, 10, 0]
  - [23, 13.874513465363133, 2.4742939173372496, 3.123396757688508, 0, 2300, 1, 6, 10, 0]
  - [24, 13.874513465363133, 2.9262657869661615, 3.5555677332061966, 0, 2400, 1, 6, 10, 0]
  - [25, 13.874513465363133, 3.203595006225564, 3.706348484086921, 0, 2500, 2, 6, 10, 0]
  - [26, 13.874513465363133, 2.8442279788678864, 3.4630956408236453, 0, 2600, 2, 6, 10, 0]
  - [27, 13.874513465363133, 2.789494746101082, 3.9881901469142886, 0, 2718, 2, 6, 10, 0]
  - [28, 18.251333040194883, 2.802646488128363, 3.96932763667131, 0, 2843, 3, 6, 10.01, 0.01]
  - [29, 18.251333040194883, 2.4247272602150165, 4.042526850411824, 0, 2900, 2, 6, 10.01, 0.01]
  - [30, 18.251333040194883, 2.800579389900582, 3.22740306653805, 0, 3000, 3, 6, 10, 0]
  - [31, 18.251333040194883, 2.859814212858723, 4.302978563234196, 0, 3114, 2, 6, 10, 0]
  - [32, 18.251333040194883, 2.369030133933858, 3.71351271434951, 0, 3249, 2, 6, 10, 0]
  - [33, 18.251333040194883, 1.9204475894029356, 2.8893897422392048, 0, 3300, 2, 6, 10, 0]
  - [34, 18.251333040194883, 2.0202313626341137, 2.8295381103554096, 0, 3400, 3, 6, 10, 0]
  - [35, 18.251333040194883, 2.216171351219056, 2.6572465973408432, 0, 3500, 3, 6, 10.01, 0.01]
  - [36, 18.251333040194883, 2.4324663569130753, 3.0048877245940937, 0, 3654, 2, 6, 10, 0]
  - [37, 18.251333040194883, 2.9324766353045573, 3.7685604850438716, 0, 3760, 3, 6, 10, 0]
  - [38, 18.251333040194883, 2.584949853262738, 3.14039988389415, 0, 3842, 2, 6, 10, 0]
  - [39, 18.251333040194883, 2.0744941861673767, 2.887804356656807, 0, 3900, 3, 6, 10, 0]
  - [40, 18.251333040194883, 2.5793242572306467, 2.9803291517376578, 0, 4000, 2, 6, 10, 0]
  - [41, 18.251333040194883, 2.298470854576402, 2.9489496200696266, 0, 4149, 3, 6, 10, 0]
  - [42, 18.251333040194883, 2.0278949534705895, 2.9297346010377665, 0, 4200, 3, 6, 10, 0]
  - [43, 18.251333040194883, 2.4346739329192064, 3.0426611922744407, 0, 4300, 2, 6, 10, 0]
  - [44, 18.251333040194883, 2.666122010240981, 2.979366642863306, 0, 4400, 3, 6, 10, 0]
  - [45, 18.251333040194883, 2.6501225995847046, 3.2250739175256316, 0, 4500, 3, 6, 10, 0]
  - [46, 18.251333040194883, 2.5715802608639367, 4.456547289152096, 0, 4628, 2, 6, 10, 0]
  - [47, 18.251333040194883, 1.828794274984078, 3.2214654075371705, 0, 4700, 2, 6, 10, 0]
  - [48, 18.251333040194883, 2.0725747907967, 3.4174923750519817, 0, 4800, 1, 6, 10, 0]
  - [49, 18.251333040194883, 1.8770826141580252, 3.214637372399725, 0, 4900, 1, 6, 10, 0]
  - [50, 18.251333040194883, 1.8945094420232504, 2.9868398285561946, 0, 5000, 1, 6, 10, 0]
  - [51, 18.251333040194883, 2.1783747413082875, 3.3406031610082985, 0, 5100, 1, 6, 10, 0]
  - [52, 18.251333040194883, 2.024792620597674, 3.0130053514940767, 0, 5200, 1, 6, 10, 0]
  - [53, 18.251333040194883, 1.5094946991832436, 2.8090767857167687, 0, 5300, 1, 6, 10, 0]
  - [54, 18.251333040194883, 1.68784921493988, 2.7837347101646346, 0, 5400, 2, 6, 10, 0]
  - [55, 18.251333040194883, 2.211098352940847, 2.8868923137150833, 0, 5500, 1, 6, 10, 0]
  - [56, 18.251333040194883, 1.9767893517165431, 2.7970470205827827, 0, 5600, 2, 6, 10.01, 0.01]
  - [57, 18.251333040194883, 1.5531835611480431, 2.559546044278452, 0, 5700, 2, 6, 10, 0]
  - [58, 18.251333040194883, 1.797431646326485, 2.567149607097315, 0, 5800, 1, 6, 10, 0]
  - [59, 18.251333040194883, 1.7028842619224387, 2.4588203624355285, 0, 5900, 2, 6, 10, 0]
  - [60, 18.251333040194883, 2.5421609326880183, 3.3871839072574574, 0, 6000, 2, 6, 10, 0]
  - [61, 18.251333040194883, 1.9152804477166165, 3.15123182129081, 0, 6100, 2, 6, 10, 0]
  - [62, 18.251333040194883, 1.459889558596565, 2.6227947325502363, 0, 6200, 2, 6, 10, 0]
  - [63, 18.251333040194883, 1.670001408818859, 2.694999838833705, 0, 6300, 1, 6, 10, 0]
  - [64, 18.251333040194883, 2.5706736876087657, 3.325090091075319, 0, 6400, 2, 6, 10, 0]
  - [65, 18.251333040194883, 2.5288941539600525, 3.6834195905356744, 0, 6500, 2, 6, 10, 0]
  - [66, 18.251333040194883, 2.2451866609680353, 3.482597046790615, 0, 6600, 1, 6, 10, 0]
  - [67, 18.251333040194883, 2.185481075778907, 3.336355548469963, 0, 6700, 1, 6, 10, 0]
  - [68, 18.251333040194883, 2.9709603859960483, 3.3453394030454167, 0, 6800, 1, 6, 10, 0]
  - [69, 18.251333040194883, 2.766519058132219, 3.3736067877543205, 0, 6900, 2, 6, 10, 0]
  - [70, 18.251333040194883, 2.3849787536993547, 3.1479080969316593, 0, 7000, 1, 6, 10, 0]
  - [71, 18.251333040194883, 2.860377418140893, 3.4868044917752554, 0, 7100, 2, 6, 10, 0]
  - [72, 18.061801911967578, 2.0317695441729553, 3.6550474506969124, 0, 7277, 2, 6, 10, 0]
  - [73, 18.061801911967578, 2.0871163444012932, 3.497086701799609, 0, 7300, 1, 6, 10, 0]
  - [74, 18.061801911967578, 1.8931267965287035, 3.2073680690331434, 0, 7400, 1, 6, 10, 0]
  - [75, 18.061801911967578, 1.531982740432375, 2.5995957797395453, 0, 7500, 1, 6, 10, 0]
  - [76, 18.061801911967578, 1.7081264400301088, 3.0779299452639535, 0, 7600, 1, 6, 10, 0]
  - [77, 18.061801911967578, 1.536375273026013, 2.880419485098954, 0, 7700, 1, 6, 10, 0]
  - [78, 18.061801911967578, 1.3330928751006974, 2.840626330903328, 0, 7800, 1, 6, 10, 0]
  - [79, 18.061801911967578, 1.7189066734135166, 2.717049737132604, 0, 7900, 1, 6, 10, 0]
  - [80, 18.061801911967578, 1.824497158591971, 2.727391087820464, 0, 8000, 1, 6, 10, 0]
  - [81, 18.061801911967578, 1.9388212692262734, 3.016806266163391, 0, 8100, 1, 6, 10.01, 0.01]
  - [82, 18.061801911967578, 1.9041402835133794, 3.015350996703769, 0, 8200, 2, 6, 10, 0]
  - [83, 18.061801911967578, 2.083744025262851, 2.6458328857881064, 0, 8300, 3, 6, 10.01, 0.01]
  - [84, 18.061801911967578, 1.5607502931885522, 2.536787814600839, 0, 8400, 4, 6, 10.27, 0.27]
  - [85, 18.061801911967578, 2.248724373484987, 3.1247501992284605, 0, 8500, 2, 6, 10.02, 0.03]
  - [86, 18.061801911967578, 2.338527518833115, 3.240557983114946, 0, 8600, 1, 6, 9.89, 0]
  - [87, 18.061801911967578, 2.1521754438313887, 3.118746451200703, 0, 8700, 2, 6, 9.85, 0]
  - [88, 18.061801911967578, 1.7370449744937946, 3.186071628939133, 0, 8800, 2, 6, 9.47, 0]
  - [89, 18.061801911967578, 2.1833157034506327, 3.381512168105957, 0, 8900, 2, 6, 9.63, 0]
  - [90, 18.061801911967578, 1.8125716617847498, 2.6495467541739237, 0, 9000, 2, 6, 9.36, 0]
  - [91, 18.061801911967578, 1.943503900585526, 2.95077819467414, 0, 9100, 2, 6, 9.7, 0]
  - [92, 18.061801911967578, 2.0640230322133157, 3.1579854989297607, 0, 9200, 2, 6, 9.61, 0]
  - [93, 18.061801911967578, 1.9270703767752813, 2.644003642565078, 0, 9300, 3, 6, 9.65, 0]
  - [94, 18.061801911967578, 1.817066077774377, 2.602735486458462, 0, 9400, 2, 6, 9.7, 0]
  - [95, 18.061801911967578, 1.7199859277035614, 2.737306154571334, 0, 9500, 3, 6, 9.74, 0]
  - [96, 18.061801911967578, 2.317471217259522, 3.540235344530122, 0, 9600, 3, 6, 9.4, 0.01]
  - [97, 18.061801911967578, 2.2853008351385378, 3.730468768772553, 0, 9700, 3, 6, 9.49, 0]
  - [98, 18.061801911967578, 2.138051332130139, 3.3142145257472095, 0, 9800, 3, 6, 9.53, 0]
  - [99, 18.061801911967578, 2.687455301988348, 3.466694425419557, 0, 9900, 3, 6, 9.62, 0]
# checksum b82654158da822f0
