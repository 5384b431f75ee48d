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

rng: 15487803820026824380 1322266052827361645 720021280516133969 8302390730808110821 10600702052101769122 3472961367785038748 12104438449960688612 12075304172378791652 11230379351006019618 13927755719499622751 9947064576586616180 16270668337808766694 7105391146429139342 6368110968809632538 10227354940224451203 2009729719771984742 8210223880356807759 2125506652795613517 11691874899262569889 1816011493058058092 8938616042210175654 8643801591015941829 2895479359346650795 877096585881344940 14969550618261187885 10542044167895415986 4907838170970047635 14521707090295238249 1365778858686413534 7148819854589474735 8613810919831637175 2255900576782877874 15797133529809274409 8718226379309404921 10857871738844919828 2299001106013728303 3639609315399210611 4308450062477185775 7296814581566431225 14771551872571049774 5672017220618085632 4360292327808238779 1678531969720730580 5472939497437916334 6189193839614775926 9738051267575036520 3209190949252949383 9221060172931450586 1904549105369142546 17834586329769778113 7726242778753445835 3023284919703129147 3482820699763232726 8337783112785409964 7642164068875652407 3350941742095641885 214850455218539626 6238122651802238075 9709088147637599421 13107761562050390258 7796846513849485649 2261487353022675785 36801959344908761 17133081711110115548 6783093735087722561 7288545308319545400 10776676613063325971 135784735614895054 13621448332287192300 11508121587905697400 13707565282277518160 14129759620411837632 16809337277018002551 1095464393166398623 9287943037719125842 9236552873205173778 5374127763761019816 18186413972820534158 8566879968125899016 10967171503864605148 6872904874949327555 10169051847883527645 5418587267872049761 10137286191186467443 14852553303212049329 15116894797769704090 8051087816781617024 15924967977532599953 11302673687093853551 5195228235266198948 12610901162950696343 4055308618404138651 18156925527985614675 1272791159220284927 15482594107631409404 9044009420813020101 2830502336178759602 657261127276608824 3035520367507167703 12079894451487534112 13745754096747863575 1216157941330817934 13564087734954445114 4833314121761327861 18331132091570362584 17933332932660240166 11541072335409895830 2104021835952855464 5109972413405863577 1990257527500248937 6175060359519508873 6942788713903595687 9732179221422181785 5396739479388297107 6341612097234762516 9630601381943059780 17118791290810105416 13472048899718806031 124281411551916079 12666912611711291133 4854607306274057308 10964084157559757523 9707846856942202811 12295422945027511957 7485582635539337586 6961423267671268919 7417133843251990247 5952359087513254252 17422225764551475143 17016672142810097757 2020955578651696487 530102983778179570 7839076669491830215 2265304850120727246 3990266695782762811 1011019959781268646 4168142045658880875 1992194250591931667 14515260051791343157 515040354851970487 13544566708546106889 15202762700904542336 3684168871605265083 16515965692386978108 786341721248418518 493975976531293919 4569634335000232585 2377324200112787927 6137412996447886288 15221401465568910682 15419949413021399773 15839864952635443250 14668919952493880064 17203759776507025731 11076123841952276660 4814337620468471596 3276372995126360630 13330707461176752567 15380313825189508489 7608668043872943181 6742595909035195389 9926269733548478915 5303295152298663394 15870996111700026288 1863343982212780156 15474662078998788285 8418824543539044002 7979686916956647602 14499978326111795675 2255608236417588762 13565949603763074125 5432851103678322392 1367891647791515888 8461589615723204756 3789111437004782666 6550777486592000777 11796303197562352141 10007191455291948462 14414773230772745777 9458918524643983030 6673600929214552896 2950076515621751 6304259696500704029 9836846974456886337 8639463046586012529 16288524098727096977 1660064737242110641 18430404693596133562 14670300332340025896 11357413711997167119 8511938450581499802 8802398957546253956 7639149564197101234 16882129455538712023 16386998051627917851 1406813940717848522 814890534473431454 563678377051652801 8371393390430882223 6270155705266084489 7730832187343204342 16680016168310197539 4632815700599879471 6554904841174674772 15700062515281557428 3595804390835208492 2699943244561544467 1897471425705915540 10149465280026441201 8724657099207252463 15126041662957196092 13163614014858761 8821253680618336251 13093443087231563371 6081609478317026655 11972321940149884651 806153985900030863 13282330914361699167 10169799660480256227 1954291961111042309 15999986100575734169 11060715116750971339 9364091810660037973 2546858998980111225 560719854480842714 18258739694334865075 5336554587159242501 1759938660167861847 5955074999574234617 13911431608953821915 14560326814941457695 4584165274636701019 12829602913592558128 16958447933136985069 7683820437889651044 7406327647088283794 3097233095886231647 10142698510100173330 5909496272154975938 6674460142583022809 15960932829483442435 6511305771570561156 6588684241715552191 2712861201160327239 6749759511486602691 5687325882684297417 9488300985403359919 13341598056390322684 5538450311776671514 40773193797847674 13656508442625184088 16162936229419498801 4512515905722725537 3826223704369796197 12660967648598709934 13955169074619304496 12882308993868851170 7907089363861063246 6955049640036864061 7477240513225963322 17715752910407367685 15523117666636451452 13855854789844977298 10115481488960731877 16490914625563123950 9975791343152276516 7061097965068536010 6550433502323701571 10117025045465167586 12689322689110260946 13710126904092555284 11425742752315014299 10382574658156427671 4627584658450553273 15101745411442986337 12357874782864267545 15925687134975988763 6599469382107981503 7402796028527838 724098660691274582 10991692881573350730 14017323207693681711 5285320707120174575 8252946910589333071 4343487956079015964 3547705424285515060 9664061220507531635 1331169102317308568 7377124820190979799 8325932009862747945 81220937760954482 9136509676973078012 9695073551029195106 15125132130273522710 3070416165587619628 3850321524275769878 17425945298362175865 6063907241378584137 2211261020361803789 2306336056008689752 1008363499466803510 8890508684402600070 11122625274640829841 15961510523897540084 8105377921042429255 13778861132104090899 6278133806281800490 6632734065465344818 3718455848076323869 6152047381010323982 7314073516252156439 1160437142938391666 15
next_genome_id: 10100
next_species_id: 23
threshold: 6
innovations:
  next_node: 12
  next_innovation: 20
  connections: [[0, 5, 0], [0, 6, 5], [0, 10, 16], [1, 5, 1], [1, 6, 6], [1, 7, 10], [1, 9, 14], [2, 5, 2], [2, 6, 7], [2, 8, 12], [3, 5, 3], [3, 6, 8], [4, 5, 4], [4, 6, 9], [4, 11, 18], [7, 6, 11], [8, 6, 13], [9, 5, 15], [10, 5, 17], [11, 6, 19]]
  splits: [[0, 5, 10], [1, 5, 9], [1, 6, 7], [2, 6, 8], [4, 6, 11]]
genomes:
  - id: 10000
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
  - id: 10001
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
      - {innovation: 1, source: 1, target: 5, weight: -0.8758332085841367, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7918307958695343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.38223107343779694, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2129492346305284, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.750382964393458, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8094798810657685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8303675615525312, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4013449941716214, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6594223007979476, enabled: true}
  - id: 10002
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
      - {innovation: 0, source: 0, target: 5, weight: -3.551604603828689, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6599896898062855, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7918307958695343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11109537402329162, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2129492346305284, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.92086897712058, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4087716873462015, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11625991648100675, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4013449941716214, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.790791854612331, enabled: true}
  - id: 10003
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
      - {innovation: 0, source: 0, target: 5, weight: -3.458847936726365, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.36556445982889435, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.808272567030961, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8799747824953335, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.162794429139133, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.92086897712058, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9418335550090311, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8699740072496142, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.919521957633225, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.2235356577113645, enabled: true}
  - id: 10004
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
      - {innovation: 0, source: 0, target: 5, weight: -3.5030697784164295, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2781217869797698, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.78731916369544, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.660989367053368, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.923847568007907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1880764399122234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4630749101537126, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21031609696779796, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1246093394708874, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.8789220227219507, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.481022824942652, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6730706422735288, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5971819354330918, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2428264429129534, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.0059308007613055, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1880764399122234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5771010696017562, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21031609696779796, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04674435934886689, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.160768026068369, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5233660439363126, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6584014063405319, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.977615517526306, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1060186806240235, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2129492346305284, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.44480942250673994, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3522183537292524, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48225571279314283, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7289945954460781, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6594223007979476, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.2070988348301634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.36556445982889435, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.468638303573588, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06729922265485966, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.723640388547811, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.92086897712058, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9418335550090311, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12299625008949419, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1319245976324845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.019310648592592, enabled: true}
  - id: 10008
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
      - {innovation: 0, source: 0, target: 5, weight: -4.8835316453417885, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6428112973498423, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.352604613012714, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.44651391291287745, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.494728485408653, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.9713126980237266, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9418335550090311, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7979642324659604, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.054762810295866, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.2235356577113645, enabled: true}
  - id: 10009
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
      - {innovation: 2, source: 2, target: 5, weight: -5.477236801033889, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.5117523285560677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.723640388547811, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.92086897712058, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9418335550090311, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10116663011828926, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8473484623230736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.7447337725635874, enabled: true}
  - id: 10010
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
      - {innovation: 1, source: 1, target: 5, weight: 0.19397116826724628, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.776526331732736, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3481315699571588, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.657490136272978, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.247073763056132, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.043933141614712, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7055694890307351, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7899532113439071, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.277051712478257, enabled: true}
  - id: 10011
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
      - {innovation: 0, source: 0, target: 5, weight: -4.820756054405429, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8305369945077649, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.477236801033889, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06729922265485966, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.4560812713491798, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.788897222916261, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9418335550090311, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7088391750867338, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21514751532013676, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.438076270596796, enabled: true}
  - id: 10012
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
      - {innovation: 0, source: 0, target: 5, weight: -2.937517851338276, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.19397116826724628, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.9183878469378195, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06729922265485966, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.8848681714376427, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.147533984123458, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9418335550090311, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3619428082634818, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4839889652453389, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6594223007979476, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.8999388571172866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6584014063405319, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.619186533587808, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.022171424498594244, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6365540195827148, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.147533984123458, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4630749101537126, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10116663011828926, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8910778644476359, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6389354869437978, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.8984682711981367, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9648023425286194, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.165772046529867, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.40541789062888794, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7483955936624396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6526205139504968, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5771010696017562, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.14394730712343218, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18899661373393717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6594223007979476, enabled: true}
  - id: 10015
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
      - {innovation: 0, source: 0, target: 5, weight: -4.273044424159376, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.19397116826724628, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.158701230916225, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.44651391291287745, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.6608717115691105, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.018089120110083, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8123447934096188, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3619428082634818, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.054762810295866, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6389354869437978, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.6559454171793355, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7512121981021889, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.477236801033889, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06729922265485966, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.723640388547811, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.92086897712058, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.10152858015407129, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12299625008949419, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2127340596944114, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.130721255303028, enabled: true}
  - id: 10017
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
      - {innovation: 0, source: 0, target: 5, weight: -3.730624872686164, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8305369945077649, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.477236801033889, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9271321720646188, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.923847568007907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1880764399122234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9418335550090311, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21031609696779796, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21514751532013676, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6594223007979476, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.8386986015465268, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3301875141509281, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.140528134980578, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7332561154418065, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2129492346305284, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.92086897712058, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3617049303196448, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.05841438071196797, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7289945954460781, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6594223007979476, enabled: true}
  - id: 10019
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
      - {innovation: 1, source: 1, target: 5, weight: -0.6310508439823064, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.308031192627741, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0730509931067663, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.2316445231814654, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.92086897712058, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9233282705446502, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.0302095676089017, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4389383293003388, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.526478623199633, enabled: true}
  - id: 10020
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
      - {innovation: 1, source: 1, target: 5, weight: -0.8305369945077649, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.477236801033889, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.48029201341676764, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.723640388547811, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7905471177008176, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9418335550090311, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12299625008949419, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21514751532013676, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.58217517458418, enabled: true}
  - id: 10021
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
      - {innovation: 0, source: 0, target: 5, weight: -3.4144257470593584, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.850262532446403, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.158701230916225, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.44651391291287745, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.689893752983301, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.147533984123458, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4630749101537126, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.371116423399545, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.054762810295866, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6389354869437978, enabled: true}
  - id: 10022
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
  - id: 10023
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
      - {innovation: 0, source: 0, target: 5, weight: -3.489094808894474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6584014063405319, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.977615517526306, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6771808431015018, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2235951433333887, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.92086897712058, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.24218664360114928, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.24045438786825868, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.41504187478949617, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.978413099328605, enabled: true}
  - id: 10024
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
      - {innovation: 0, source: 0, target: 5, weight: -4.6640798642542975, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6599896898062855, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.165772046529867, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1128271591524369, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.4468174230565136, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8957836027712966, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.382105346967726, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21031609696779796, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8473484623230736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.1740280398191496, enabled: true}
  - id: 10025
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
      - {innovation: 0, source: 0, target: 5, weight: -3.6559454171793355, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.901204031014819, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.808272567030961, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22110433842737315, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.657490136272978, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.92086897712058, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17455165292610997, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03501391777666657, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.919521957633225, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.628214214251965, enabled: true}
  - id: 10026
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
      - {innovation: 1, source: 1, target: 5, weight: 0.19397116826724628, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.653122760357377, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7332561154418065, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.6387365958431146, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5372682960607347, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9418335550090311, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3619428082634818, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8473484623230736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.019310648592592, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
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
      - {innovation: 6, source: 1, target: 6, weight: -1.1485135445942132, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.33032845400857097, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0615294604287902, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.3714619456995956, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0811695560929695, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09159007923700663, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.776526331732736, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7458995407365521, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.657490136272978, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0093671906117345, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9418335550090311, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3118068210339679, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.919521957633225, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.3714619456995956, enabled: true}
  - id: 10029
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
      - {innovation: 4, source: 4, target: 5, weight: -1.6507618871476377, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.92086897712058, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9796660531026686, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0885621407058792, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0599676627549166, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.438076270596796, enabled: true}
  - id: 10030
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
      - {innovation: 1, source: 1, target: 5, weight: -0.1840732230254512, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7918307958695343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.38223107343779694, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2129492346305284, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7633431632699046, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8094798810657685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11625991648100675, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5745192801135722, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6594223007979476, enabled: true}
  - id: 10031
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
      - {innovation: 6, source: 1, target: 6, weight: 2.057063246349107, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8369403159584344, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.054762810295866, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.2235356577113645, enabled: true}
  - id: 10032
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
      - {innovation: 2, source: 2, target: 5, weight: 0.9601496635423392, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.660989367053368, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.977097163290454, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1880764399122234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4087716873462015, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3634461162782071, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1246093394708874, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.062505583659051, enabled: true}
  - id: 10033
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
      - {innovation: 3, source: 3, target: 5, weight: -0.13231448498625714, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.494728485408653, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.4167955853614993, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5771010696017562, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0062756527040152416, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18899661373393717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.2235356577113645, enabled: true}
  - id: 10034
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
      - {innovation: 0, source: 0, target: 5, weight: -3.730624872686164, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6599896898062855, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.78731916369544, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.113558231322384, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.4316231682138785, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1880764399122234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4087716873462015, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21031609696779796, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1246093394708874, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.912715308327819, enabled: true}
  - id: 10035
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
      - {innovation: 1, source: 1, target: 5, weight: -0.19880482713279365, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.344830893245651, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3481315699571588, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.657490136272978, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0093671906117345, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17455165292610997, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3118068210339679, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0615294604287902, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.3714619456995956, enabled: true}
  - id: 10036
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
      - {innovation: 0, source: 0, target: 5, weight: -4.329448944168543, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8305369945077649, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.8255548586595265, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6597654321793783, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.6309310735030804, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.92086897712058, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9418335550090311, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.371116423399545, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21514751532013676, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.382335550814211, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.730624872686164, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6599896898062855, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.949399301435589, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6965190428756867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.923847568007907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8790448945239762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4087716873462015, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0062756527040152416, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2616179365542114, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.19764132620363, enabled: true}
  - id: 10038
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
      - {innovation: 1, source: 1, target: 5, weight: -0.36556445982889435, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.949399301435589, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6756502297349218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7483955936624396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9595896447052759, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3528903329007005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0062756527040152416, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0027556797410664, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7397443090455225, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.7516333425655874, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.19397116826724628, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.977615517526306, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6695396668880353, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.657490136272978, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30324819736066, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.34005501463838406, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10116663011828926, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.329102409482497, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.526478623199633, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.8386986015465268, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.010584414421500377, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.1315323819238956, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4660843737464768, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.764830393732513, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.268902603737274, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8094798810657685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.05570677525112022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7289945954460781, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6594223007979476, enabled: true}
  - id: 10041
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
      - {innovation: 1, source: 1, target: 5, weight: 0.19397116826724628, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.776526331732736, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13974680641895487, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2129492346305284, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3209328623023042, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8094798810657685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3118068210339679, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7289945954460781, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6594223007979476, enabled: true}
  - id: 10042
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
      - {innovation: 0, source: 0, target: 5, weight: -4.248989758044384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.13797935424583463, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.413410921616442, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.44651391291287745, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7399346899377135, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.957437452996646, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17455165292610997, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3118068210339679, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2029176563182974, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6624052390525033, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.273044424159376, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8595932379035728, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.50280735062962, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.095601958680035, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.689893752983301, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1470682526494043, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3522183537292524, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.371116423399545, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8473484623230736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6389354869437978, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2574066608148877, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.19397116826724628, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.977615517526306, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06729922265485966, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.6608717115691105, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.92086897712058, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3522183537292524, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.354922300197097, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8473484623230736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.099500704297334, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.973589791056241, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.19397116826724628, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.776526331732736, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.058429229075214195, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.657490136272978, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0093671906117345, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17455165292610997, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3118068210339679, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0615294604287902, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.277051712478257, enabled: true}
  - id: 10046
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
      - {innovation: 0, source: 0, target: 5, weight: -3.6559454171793355, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2781217869797698, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.808272567030961, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06729922265485966, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.5511969971834847, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.92086897712058, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9418335550090311, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.463178647419368, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.054762810295866, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.58217517458418, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.220779341729726, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3301875141509281, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.413410921616442, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.063918952328724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2129492346305284, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.9713126980237266, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9418335550090311, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8369403159584344, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.626158754598024, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.2235356577113645, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.8386986015465268, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3301875141509281, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7918307958695343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.38223107343779694, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2129492346305284, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.92086897712058, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8094798810657685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4107284688428036, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0422407273468037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6594223007979476, enabled: true}
  - id: 10049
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
      - {innovation: 4, source: 4, target: 5, weight: -2.674626967707214, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0093671906117345, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17455165292610997, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3118068210339679, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8473484623230736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.3714619456995956, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.618142789084956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.013688557549255909, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.1315323819238956, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4660843737464768, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.0622810503460514, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.92086897712058, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.27443204812247335, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.05570677525112022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7289945954460781, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6594223007979476, enabled: true}
  - id: 10051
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
      - {innovation: 0, source: 0, target: 5, weight: -4.248989758044384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5294499675528493, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.949399301435589, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.44651391291287745, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7669551680857194, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.92086897712058, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9796660531026686, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.22348679601081706, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.054762810295866, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.2235356577113645, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.248989758044384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1332601652401517, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.413410921616442, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.44651391291287745, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.494728485408653, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.9713126980237266, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9418335550090311, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8369403159584344, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.054762810295866, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.414405723132503, enabled: true}
  - id: 10053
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
      - {innovation: 0, source: 0, target: 5, weight: -2.8999388571172866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6599896898062855, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.977615517526306, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.660989367053368, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6255507844083557, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1880764399122234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3343024841329955, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10116663011828926, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1246093394708874, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.00945052422296, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.7516333425655874, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3004191905828144, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4358924405784346, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06729922265485966, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.657490136272978, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0093671906117345, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8527065540194434, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12299625008949419, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.919521957633225, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.288497048022912, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.274763295626566, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.36556445982889435, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.98591313646485, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5075573653928425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.723640388547811, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.92086897712058, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9418335550090311, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12299625008949419, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8460524900218012, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.58217517458418, enabled: true}
  - id: 10056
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
      - {innovation: 0, source: 0, target: 5, weight: -3.8984682711981367, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.36556445982889435, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.165772046529867, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.095601958680035, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7483955936624396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6464387826416664, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5771010696017562, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10116663011828926, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.09007764421581754, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6594223007979476, enabled: true}
  - id: 10057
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
      - {innovation: 0, source: 0, target: 5, weight: -2.6296610734291788, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8305369945077649, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.776526331732736, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3481315699571588, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.723640388547811, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.683711996738213, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9418335550090311, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3118068210339679, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0615294604287902, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.3714619456995956, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.3782645197986527, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.36556445982889435, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.165772046529867, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4096581600049087, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7483955936624396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6137306934430709, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.10152858015407129, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12299625008949419, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8473484623230736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.562315888580506, enabled: true}
  - id: 10059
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
      - {innovation: 1, source: 1, target: 5, weight: -1.112163312727467, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.165772046529867, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06729922265485966, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7483955936624396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6464387826416664, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1741222254292265, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.11374233597795891, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8473484623230736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.2370210719968786, enabled: true}
  - id: 10060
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
      - {innovation: 1, source: 1, target: 5, weight: 0.48940478753563116, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -6.018623615892843, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11738735764312658, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6255507844083557, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.92086897712058, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.043933141614712, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7055694890307351, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7899532113439071, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.962134811377432, enabled: true}
  - id: 10061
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
      - {innovation: 1, source: 1, target: 5, weight: -0.36556445982889435, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.477236801033889, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11550898267267842, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2129492346305284, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.92086897712058, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8094798810657685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.19639368485961767, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21514751532013676, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6594223007979476, enabled: true}
  - id: 10062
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
      - {innovation: 0, source: 0, target: 5, weight: -2.4866461845206307, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6599896898062855, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.949399301435589, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06729922265485966, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6325565737869474, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3409306108932713, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3999579927294157, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12299625008949419, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8473484623230736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.438076270596796, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9329358395110945, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4452254055808611, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.776526331732736, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3481315699571588, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.657490136272978, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6464387826416664, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17455165292610997, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3118068210339679, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0615294604287902, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.132863569530516, enabled: true}
  - id: 10064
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
      - {innovation: 2, source: 2, target: 5, weight: -2.6973516857363107, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3481315699571588, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.657490136272978, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0093671906117345, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17455165292610997, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3118068210339679, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0615294604287902, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.277051712478257, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.104981312790321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.36556445982889435, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.776526331732736, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3481315699571588, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.723640388547811, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7072530314206884, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9418335550090311, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3118068210339679, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0615294604287902, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.0254212177416666, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.8386986015465268, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3301875141509281, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.477236801033889, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.98808348085075, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3235398540249492, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3353404528854824, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8094798810657685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10116663011828926, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2962461910661067, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6594223007979476, enabled: true}
  - id: 10067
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
      - {innovation: 2, source: 2, target: 5, weight: -2.1384150220555513, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.188891418727002, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.0695166478889195, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1108239063526275, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6863778581322338, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.22877779798288506, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.919521957633225, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.277051712478257, enabled: true}
  - id: 10068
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
      - {innovation: 0, source: 0, target: 5, weight: -2.432382834140089, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8305369945077649, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.477236801033889, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3024622460142481, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.8646506307609334, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.92086897712058, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17455165292610997, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12299625008949419, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21514751532013676, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6301661315917664, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.8386986015465268, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1411509553731262, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.740693685077065, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4660843737464768, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.8289856440893546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.92086897712058, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8094798810657685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.20966577511076634, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4563572121734404, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.019310648592592, enabled: true}
  - id: 10070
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
      - {innovation: 0, source: 0, target: 5, weight: -2.6042027186228727, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3301875141509281, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.1315323819238956, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.660989367053368, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2129492346305284, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.92086897712058, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4087716873462015, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.05570677525112022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4929313878998385, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.1740280398191496, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5997990289331312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.36556445982889435, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -6.018623615892843, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06729922265485966, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6255507844083557, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2124258186951251, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5771010696017562, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7055694890307351, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.030855009111107057, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.962134811377432, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.8838677984823216, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8894129312642767, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -6.018623615892843, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11738735764312658, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.127500511236143, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.92086897712058, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.07476529272797838, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7055694890307351, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8294083009161686, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.962134811377432, enabled: true}
  - id: 10073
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
      - {innovation: 1, source: 1, target: 5, weight: -0.36556445982889435, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8255905561136301, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2887501717336558, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7483955936624396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6464387826416664, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17455165292610997, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3118068210339679, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.01808132839266835, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.2515188627727487, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.6559454171793355, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8305369945077649, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.022536370658984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06729922265485966, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.851963368451641, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0178749124320392, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9418335550090311, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7065723825138396, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21514751532013676, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6594223007979476, enabled: true}
  - id: 10075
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
      - {innovation: 1, source: 1, target: 5, weight: -0.36556445982889435, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.165772046529867, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06729922265485966, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.494728485408653, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8957836027712966, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9418335550090311, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12299625008949419, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.67088883028665, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.3432652206565625, enabled: true}
  - id: 10076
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
      - {innovation: 0, source: 0, target: 5, weight: -2.576334420539916, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6004528526311341, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.308031192627741, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06729922265485966, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.912782732230394, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.101277161342448, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5360312867902741, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12299625008949419, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8473484623230736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.526478623199633, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.6319776776847816, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6060987962310297, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.413410921616442, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9507920982496101, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.099665872983616, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.147533984123458, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9418335550090311, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3619428082634818, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8873929356364035, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.2235356577113645, enabled: true}
  - id: 10078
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
      - {innovation: 3, source: 3, target: 5, weight: 0.9296840041858304, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.628644326604044, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2447085405293108, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3522183537292524, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3619428082634818, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8473484623230736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.9529354443819558, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.7951051204988127, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2938704958295174, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.775374449140028, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.660989367053368, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.923847568007907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1880764399122234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4087716873462015, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.18695788965847981, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7564268163574759, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.062505583659051, enabled: true}
  - id: 10080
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
      - {innovation: 0, source: 0, target: 5, weight: -2.9373097385212072, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.19397116826724628, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.308031192627741, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06729922265485966, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.2316445231814654, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.92086897712058, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5360312867902741, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12299625008949419, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8473484623230736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.533423040224992, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.8608653241439095, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.19397116826724628, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.671895760503114, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7802404899628161, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.2316445231814654, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.147533984123458, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5360312867902741, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12299625008949419, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9155107543303503, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8862854608458144, enabled: true}
  - id: 10082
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
      - {innovation: 1, source: 1, target: 5, weight: -0.5579834791571749, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9031541762034068, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3481315699571588, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.4468174230565136, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0093671906117345, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17455165292610997, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3118068210339679, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1246093394708874, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.1740280398191496, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.3782645197986527, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.19397116826724628, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.165772046529867, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3481315699571588, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7483955936624396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8957836027712966, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17455165292610997, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12299625008949419, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0615294604287902, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.9529354443819558, enabled: true}
  - id: 10084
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
      - {innovation: 0, source: 0, target: 5, weight: -4.248989758044384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.46729279171374627, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.477236801033889, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.095601958680035, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.494728485408653, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1470682526494043, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9418335550090311, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8369403159584344, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8473484623230736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6594223007979476, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.273044424159376, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.23434539132291718, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.093698803669816, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6881509565737352, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.470120805667211, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.147533984123458, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.02017692449326014, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9046601157540848, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8473484623230736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.019310648592592, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.618142789084956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.29271662153712485, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.977615517526306, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7332561154418065, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.6608717115691105, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.147533984123458, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3522183537292524, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3619428082634818, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8473484623230736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.905773283797503, enabled: true}
  - id: 10087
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
      - {innovation: 9, source: 4, target: 6, weight: 0.3504756473925925, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.6559454171793355, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8305369945077649, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.303104704512815, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.10976110294012631, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.723640388547811, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.92086897712058, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.34268786575434584, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12299625008949419, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21514751532013676, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6594223007979476, enabled: true}
  - id: 10089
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
      - {innovation: 1, source: 1, target: 5, weight: -0.3773219894013361, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.229437081544713, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06729922265485966, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7483955936624396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.92086897712058, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9418335550090311, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6989130325568782, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.919521957633225, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.58217517458418, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.4916808482354194, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6599896898062855, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.165772046529867, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.660989367053368, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7483955936624396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.464490193412433, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.10152858015407129, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21031609696779796, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8473484623230736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.062505583659051, enabled: true}
  - id: 10091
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
      - {innovation: 0, source: 0, target: 5, weight: -3.1993058984462266, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.013688557549255909, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -6.018623615892843, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11738735764312658, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.02790612136726, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.4165569986157127, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3522183537292524, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6942847086256435, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8473484623230736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.825141876053793, enabled: true}
  - id: 10092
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
      - {innovation: 0, source: 0, target: 5, weight: -3.3782645197986527, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.337240265957104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -6.018623615892843, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11433048667948266, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7483955936624396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.92086897712058, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.10152858015407129, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7055694890307351, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7899532113439071, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.9529354443819558, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.109125067434115, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6084077772762346, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.165772046529867, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.08773445438652, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.664134138510618, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.92086897712058, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.043933141614712, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7055694890307351, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7232943346722811, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.962134811377432, enabled: true}
  - id: 10094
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
      - {innovation: 5, source: 0, target: 6, weight: -3.264568806728305, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17455165292610997, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3118068210339679, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.535902873462181, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.277051712478257, enabled: true}
  - id: 10095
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
      - {innovation: 0, source: 0, target: 5, weight: 0.9760599422163172, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.017793185851232907, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.1315323819238956, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4660843737464768, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2129492346305284, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.92086897712058, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8094798810657685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.52780033173891, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7289945954460781, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6594223007979476, enabled: true}
  - id: 10096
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
      - {innovation: 1, source: 1, target: 5, weight: 0.9077951989089672, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.977615517526306, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6845925478525652, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.6608717115691105, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.147533984123458, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14418282593097148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3619428082634818, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8473484623230736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.019310648592592, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.551604603828689, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6599896898062855, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.0516788579571745, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.660989367053368, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2129492346305284, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.92086897712058, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4087716873462015, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21031609696779796, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.742601335330804, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.1740280398191496, enabled: true}
  - id: 10098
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
      - {innovation: 0, source: 0, target: 5, weight: -4.86446788874484, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2664158579529039, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.0516788579571745, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.660989367053368, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.4560812713491798, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.292450083737435, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.32972483857081, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21031609696779796, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1246093394708874, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.324657259786709, enabled: true}
  - id: 10099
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
      - {innovation: 0, source: 0, target: 5, weight: -3.6559454171793355, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.36556445982889435, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.304036535315022, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0352850352755804, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.723640388547811, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8957836027712966, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0005461619007794682, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12299625008949419, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4124924712340305, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.9529354443819558, enabled: true}
species:
  - id: 0
    best_fitness: 3.4175793956560203
    last_improved: 96
    created: 0
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9961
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
  - id: 20
    best_fitness: 1.0515780172765779e-118
    last_improved: 97
    created: 97
    members: [10081]
    representative:
      id: 9983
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
  - [99, 3.4175793956560203, 0.08258019900419447, 0.47660847790410926, 0, 9900, 4, 6, 10, 0]
# checksum fnv1a64 0f57957e321a9db2
