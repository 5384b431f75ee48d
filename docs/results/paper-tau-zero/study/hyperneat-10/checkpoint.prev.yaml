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

rng: 2263787119080395739 5264793820041121417 10671223797085240234 3942435004657389663 6396594682217504132 10080940601211020607 11878470321073421309 14354778243602516557 3026087010347519099 10727336494042001200 13245941846062251605 15320266141050439387 5950366657425936369 417772407187576182 1622065475784086150 10805885694836138733 3364798995903490557 15752606391889238072 2788387987157837872 2089826955645915418 9194842332111612166 16790240319670585534 12929872668972806545 4272950816526391944 12814406151757170342 8671099942020590877 16826277642050952780 18146965896745373997 12984885341631946524 4971019739585171947 15149384357864799747 11072124918837549277 12456509527995786210 299039004926865007 6829020913375930665 17872389550915795250 15254525553324848416 5087334543925020747 9274809374353775281 4552587947124638955 12327411632345392941 13997904301742642141 135966471012895095 13856629748807823563 4978122271248273421 16622260671044904882 7895656676645457030 3589204576865426779 5082157733772775218 4227144129051890864 12128323220776947726 4938707056401811868 144253075780017454 8308493926756521790 1761699974637058379 9994804853910046578 12516711716865244617 7409954098337149164 5434023615462938390 13759787647053786321 8649422806644887944 7506098703779847692 11608898758694016872 7194956177727794510 17108568546581060771 8431626874481660047 7210005720879367660 8072937611237253461 17445966797550204916 7276490027268749714 667481478341890062 11672778482430037025 13802499525390461055 17582298076101187674 5951094824220924148 8543352702445466460 11451294744601220863 3265183687652345729 13312070385075293724 17314328367698229048 15300731354588031198 13530395867379231058 12115223738674757086 6870674460550153191 17300580015435623218 3208674797096378692 822698725643083334 17870450260680952068 4815811289435487217 17857934416008122350 17111560704324761536 14282922157449112553 10683874721064126836 11973642156178252611 15838299767104878935 3213649699556269448 15501944142156945136 6006702834382971402 5427607455210015225 7126614908363860127 11900444668469032452 4192671366407136683 10601058195232142471 15793531075962422935 17502322900082337375 5148882356944133707 3759898010660214765 10876779380528335656 1879736990757087117 4525576573062431385 6940491295434929021 9686546093424011766 616468064885537290 5153104647094297144 12597652078955098470 7946247101161329459 11429147281539031128 17776551989142821673 2445199969805470763 10156717977599177629 17359840010502040720 519183063819570403 16786445618464644459 1151192348455162720 16929836972677526297 9008028066619468693 18077172317458919571 8659697521261794799 2010139235085495125 360470847220035198 17076478175113638333 4625311796774177340 15829510854393971187 3359712707270705149 16087007978276429269 14622750433872463341 6812627389093167394 4971646048394808772 4167998669976468077 9560112005163948783 4531577694585096415 8651308451557437688 10115099585286895635 8715393764014142570 15465491806364624230 2910968757671312517 16628998454303998945 368903667091127171 8320996418717785323 10799079608083875041 9821351330336556319 11058075030978856489 12563576374964321988 9714566066720874124 10980027011982992755 4742893674679533039 16955609666304278108 12048751585646275562 18139502504034055648 13055489253608714716 11844251356725019581 11898969053430730587 17674981082065346063 12848834950247656633 16139398227284900058 5737955507909143123 10953105403494533565 7805235759231040960 12406994255590062198 11805396053268226805 15320158566079191763 8464191026961308756 14500215657698282145 8329382068680329967 8868458085199859337 16240021974249574555 8402979476847278040 16239204595061156682 865239153666268791 4517611947170421132 1792910593057601132 3498169485147982144 4077278421291705677 2029719604757016683 14711966045342246497 4768349353291641349 12549021714512280533 956898084786843126 14271325883747742474 5414693104449530367 2855152646857957809 6445387591987269480 4222568520773022299 3097307307233000259 1801792333095810701 2332943250799234342 9462451860768113030 14198475946504864490 8897823211255359962 18094435828108214361 7313159105246256323 11075051087705543567 9464891783908729910 5181494617698368045 5699562308940175741 6083082036240878409 18103114503520420192 16422896020564237817 2572241192161630632 8667791293846193925 9639530226353974624 11006739889985373871 17155111585870219979 17024786646760449611 11514703453778758953 2882524734517790533 302682807024569473 8131205930260733795 13034674515423701292 7247398953340995788 10826689017468943192 11665894156161379036 9961964760419544673 13548050837988601878 8992110031635331207 13789267493645167813 2607779393541881974 5236292014298751110 9649833291048622091 11631838254028023262 17017770856537240659 4980873852176774536 7893853497410285439 16974037685639902206 6330981487704249609 14643412543669236127 18395364031242274310 3874426086919108934 6344445270900276682 8138685284475781625 745594671017477869 13826894932856154678 13108817038922195370 12570150907261191227 16961268836391956464 13194903473735494726 4616883193224213057 9757842561969948129 2365220324590901553 555178075761777056 13538826714288579683 1801511918517088603 435589078620120826 15064926083062032326 9056101026386514703 10768422227527600027 14708673067504388872 8112914934272704010 11019531116269637975 5281530727103689351 11135757583003523945 11166918000583648006 5037351838690891626 13363018146141034005 17064756275293410443 6001898475108613221 2827393246254949140 7953711595884293179 14425229755835638149 4221027387340488208 10038892109711517325 12990388700574641114 11063873501690980450 2261721357487257751 10627373942330735020 8652854027966442068 3759061028387261419 2125354070542554227 15128494947042863836 10211768923877773648 5623463308987203975 15195285079963903621 14117370396110680622 2692743754961640998 9498734664806655248 7907490006515215075 12364847138115503808 4608644618145505899 7285287917902956809 10974525534805270807 9893253859274075553 11645819776217041264 16960424424319978456 10100516904437925235 8118683134462848357 1223986813573762647 4971735937998299735 16329585226147730316 2109268668371390974 4563804349938848173 17280738802742004765 4237845632422940519 18107279297734603156 13845350819945466594 2041283808753796327 13808192417847305413 17622541391045897286 10761734515323864124 12606219308572301551 6141737405670307009 10834871897510741908 10779115534389366251 76
next_genome_id: 10000
next_species_id: 23
threshold: 6
innovations:
  next_node: 12
  next_innovation: 20
  connections: [[0, 5, 0], [0, 6, 5], [1, 5, 1], [1, 6, 6], [1, 8, 12], [1, 11, 18], [2, 5, 2], [2, 6, 7], [2, 7, 10], [3, 5, 3], [3, 6, 8], [3, 10, 16], [4, 5, 4], [4, 6, 9], [4, 9, 14], [7, 5, 11], [8, 5, 13], [9, 5, 15], [10, 5, 17], [11, 6, 19]]
  splits: [[1, 5, 8], [1, 6, 11], [2, 5, 7], [3, 5, 10], [4, 5, 9]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.06535212423552106, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0691012565607458, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8887006823822305, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.895178051010961, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.055784868944475, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10546020123903614, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9743985498035157, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.038230034461721, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6206432250284368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.09123058699869957, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3838488430081107, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5304616653531486, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.770984102326994, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4175894492638714, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.23684822663579233, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1432264077166383, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1913616290602471, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.816614084138596, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1114609718816766, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5764118532116888, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3011082277659052, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9726459564954508, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7031623996494436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2780491488549472, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7699662051704651, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.34206968038742, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3204080239623087, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.2692947954316764, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3145748612892605, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8433006878231702, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.43254160584635304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2944652355604678, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6465945551481848, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.4603129281040514, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3988720412783907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0849044666666179, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1895598451562044, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.295970267205483, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6127411803726681, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.041158674879166524, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.06535212423552106, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5963942696818765, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3326788794187677, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.5033342844780977, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2315927541744967, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10546020123903614, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0220395003482179, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.038230034461721, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.22754398646510487, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8707534865283, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3011082277659052, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4673623779310425, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8887006823822305, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2780491488549472, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0277586931260356, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4420860254643758, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8623659089850201, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.089809376325767, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7917267629021982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.37101520960080475, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0949905363362109, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7089082172133705, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.757442029913024, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.4603129281040514, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.05075277679282664, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0187870924977178, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2621031429265615, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5381816905718604, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6127411803726681, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.041158674879166524, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6453251335603654, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.576906775339267, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8313976632857599, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.622895480785396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.67989454118743, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.24171805590796303, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5183995593749946, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.911431284943952, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.665789996841393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8433006878231702, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5585787091089105, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5963942696818765, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.184051004930521, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4102720456907067, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2315927541744967, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.46088772717513715, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8556516041515806, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.911431284943952, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7783799352847428, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.364969043283577, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6453251335603654, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0222986686072226, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.20050858438642294, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2780491488549472, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1062818100324716, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.014356999016250982, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5641419766976127, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.496618700108746, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3145748612892605, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8433006878231702, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0074905111868226, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6498005858153273, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3095989000459395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2548507408173917, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.23684822663579233, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4149128376839939, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.994959142887011, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.183661836187182, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.134090582166838, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3216312845696041, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0949905363362109, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2944652355604678, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.31674058384950093, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2780491488549472, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.102272339751301, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0187870924977178, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1359058154815076, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8301202905122185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7917267629021982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.041158674879166524, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0949905363362109, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4452903745943468, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6465945551481848, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.8848486530406863, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0277586931260356, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0187870924977178, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.493142498955204, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.837674383985216, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6127411803726681, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10452281225572779, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5585787091089105, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5614629846013763, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9308960107717426, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4102720456907067, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.457480934266408, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1459564887160676, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.994959142887011, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.833875410721988, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.47047806267340575, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5764118532116888, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6453251335603654, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0222986686072226, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7031623996494436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2780491488549472, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1062818100324716, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.34206968038742, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9786293129869671, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.890283030883244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1478204401284187, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8433006878231702, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.06535212423552106, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.309943612202474, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2923521146165776, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2617200103293733, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.055784868944475, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07126198037986398, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8623659089850201, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.891400518292194, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6206432250284368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7320289177249296, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0398658615238894, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.576906775339267, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8313976632857599, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.622895480785396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0121418551445256, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.938259582777121, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5183995593749946, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.911431284943952, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.665789996841393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8433006878231702, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5266552467110046, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3488064629667085, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8887006823822305, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.8848486530406863, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1825117297723906, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5449694750314742, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7969060513486648, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.921759608302622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9787317136701337, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7320289177249296, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.46558626835644945, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7232040687602832, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7031623996494436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1696262815112606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8377004035932216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06416366298668201, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6927986990588404, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.5314936974002906, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.15804692694278616, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8523917703504642, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4420230244603736, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3488064629667085, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2923521146165776, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.326534056622513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1825117297723906, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.30364616680813006, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2570766232949309, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.663342275757548, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6127411803726681, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7320289177249296, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1653029741231824, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0691012565607458, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4265741148286364, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1536799077585966, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2315927541744967, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6865518200225909, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0149372756482218, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.038230034461721, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.22754398646510487, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.637230030606232, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.06535212423552106, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.072866009067445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9701431924009476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2780491488549472, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5398009819886526, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8656552394491207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4145894767033593, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.816614084138596, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7917267629021982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6726835273085567, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.06535212423552106, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.418856698352273, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8887006823822305, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.895178051010961, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6671825398856069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5526876598263557, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4537747683392928, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9605787333390756, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6206432250284368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.37101520960080475, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0074905111868226, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7232040687602832, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7031623996494436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4175894492638714, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7329931137727704, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4149128376839939, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.994959142887011, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.183661836187182, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9616463019541521, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.354939018933446, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3011082277659052, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.072866009067445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8887006823822305, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.8848486530406863, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.102272339751301, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7539608498542207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3314339121520677, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.891400518292194, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8613883484950894, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5764118532116888, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3011082277659052, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4452903745943468, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8887006823822305, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.8848486530406863, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0277586931260356, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7539608498542207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.976337998857989, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.210333182978864, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8613883484950894, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2050805771174285, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.08932753870431964, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7232040687602832, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8887006823822305, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.895178051010961, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6671825398856069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0755159681810611, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9596422293655449, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.816614084138596, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6206432250284368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.33108687026945627, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2799808422831631, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0785821200373127, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0499157793687424, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.786160943280074, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.055784868944475, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1432264077166383, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7804347162212397, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.833875410721988, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6206432250284368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8313660925548934, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1653029741231824, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6498005858153273, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9309353225050794, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2548507408173917, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2315927541744967, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2455829118367584, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5229401694062392, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.955571684755366, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.22754398646510487, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2377596087818729, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5929993380904166, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5304616653531486, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.770984102326994, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.1582520186128384, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2625043197082866, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0755159681810611, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3614931126373426, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.833875410721988, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5312764572163942, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6726835273085567, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3011082277659052, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6097629895419645, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8887006823822305, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.845404908445756, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.055784868944475, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07729143140460104, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.287503877701249, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.038230034461721, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7917267629021982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9320308813217993, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.06535212423552106, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5061088928399319, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2698755575581193, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.895178051010961, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0379190279947796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0187870924977178, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1895598451562044, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.038230034461721, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6206432250284368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.09123058699869957, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.550172138157948, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7232040687602832, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5735141514414955, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.9248279099487666, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8377004035932216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07126198037986398, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8623659089850201, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.50692936040144, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1156179725389066, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.747914204085712, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3839527360900863, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7232040687602832, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7031623996494436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.7579228832077884, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.27471774064270194, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0795715581886858, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.45496524012332, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.816614084138596, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6850080675486618, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8523917703504642, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5643646035651209, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.20805022419653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8887006823822305, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.622895480785396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0121418551445256, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7539608498542207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5183995593749946, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.911431284943952, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8613883484950894, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8433006878231702, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9263896373188087, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4452903745943468, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0966224196974348, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.8848486530406863, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8622571114646169, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0187870924977178, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1895598451562044, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.891400518292194, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3145748612892605, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4787682361488397, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3011082277659052, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5790148656468785, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7031623996494436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2780491488549472, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1062818100324716, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10413213351984743, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7459055269083938, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.955571684755366, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.298985134524705, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5764118532116888, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.06535212423552106, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.910170511838965, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8887006823822305, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.895178051010961, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6671825398856069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0755159681810611, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4537747683392928, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.8921410759816886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6206432250284368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.33108687026945627, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3838488430081107, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1411498147046313, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.770984102326994, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.02632331977717306, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0277586931260356, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7539608498542207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8623659089850201, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.833875410721988, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8613883484950894, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8429145971598522, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3011082277659052, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.072866009067445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.011626953585674227, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2780491488549472, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.102272339751301, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7825398275972619, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9743985498035157, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.911431284943952, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6206432250284368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.09123058699869957, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3011082277659052, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0785821200373127, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2633354721596557, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.4603129281040514, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.48500242357843226, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0187870924977178, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.976337998857989, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.891400518292194, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9938401933554599, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1421550569206552, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4078075895431392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3488064629667085, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.27928273501053025, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.5396368429460368, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1825117297723906, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4028282863110904, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.043729456433014, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.663342275757548, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6648853661428555, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.041158674879166524, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.120159733038224, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7932459313893103, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2923521146165776, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.143202013846997, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1825117297723906, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0187870924977178, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.976337998857989, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.663342275757548, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6127411803726681, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7320289177249296, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1943654665519312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.072866009067445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.647955907079283, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.015845017026921, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4708410431450514, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7539608498542207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.576949201809056, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.4272970205721505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7777456170340383, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07752279896814596, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1943654665519312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.072866009067445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0800025702758926, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2780491488549472, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2625043197082866, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0755159681810611, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3614931126373426, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.4272970205721505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7917267629021982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6726835273085567, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3838488430081107, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5304616653531486, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8313976632857599, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2548507408173917, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0121418551445256, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1432264077166383, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.994959142887011, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.833875410721988, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.02910515418417725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8433006878231702, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6453251335603654, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7455367427199249, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2698755575581193, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6165134095289084, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8622571114646169, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0187870924977178, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1895598451562044, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.561061304814656, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3145748612892605, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9083958912732397, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0398658615238894, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.576906775339267, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8313976632857599, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.622895480785396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0604564951044062, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.938259582777121, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5183995593749946, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.911431284943952, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.665789996841393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8433006878231702, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5585787091089105, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7454698146999839, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7031623996494436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.4603129281040514, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.457480934266408, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10546020123903614, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9743985498035157, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.911431284943952, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9321846243481973, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.09123058699869957, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5299019789997373, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.072866009067445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8887006823822305, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6708579821394296, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1593366272832624, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2455829118367584, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.287503877701249, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.891400518292194, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5307926384981836, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.37101520960080475, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.550172138157948, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2944652355604678, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8381143145481368, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.4603129281040514, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3988720412783907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06416366298668201, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1895598451562044, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.530758695705768, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8818242474771254, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.041158674879166524, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6453251335603654, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0222986686072226, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.36829278055969183, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6165134095289084, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8622571114646169, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06416366298668201, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5861135647892332, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.8965732421019, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3145748612892605, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8523917703504642, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4107683574652096, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0785821200373127, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8887006823822305, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.786160943280074, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7346329297055378, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2940856040726434, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0052627071500033, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.891400518292194, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6206432250284368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1421550569206552, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4078075895431392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.072866009067445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.31674058384950093, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.386563071664452, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.102272339751301, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2455829118367584, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.287503877701249, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.06366979419608, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6648853661428555, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7320289177249296, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0398658615238894, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2866333866104496, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8887006823822305, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.622895480785396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0455672207164581, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.938259582777121, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.833310185663988, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.911431284943952, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8613883484950894, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07752279896814596, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.26071083103955117, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0598864259871439, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8887006823822305, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.21912882081374452, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.457480934266408, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.07810076024916641, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.109413167293819, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.0073078884603985, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.873962006429966, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.09123058699869957, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5585787091089105, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9541930506462502, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2894759717227084, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4829476969747344, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.457480934266408, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3500742215701069, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9743985498035157, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.911431284943952, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6206432250284368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2377596087818729, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.06535212423552106, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.22997310654119363, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8887006823822305, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.895178051010961, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.055784868944475, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5165197468224255, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9743985498035157, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.038230034461721, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6206432250284368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.09123058699869957, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0658335920317734, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7821541608652378, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7031623996494436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2780491488549472, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.457480934266408, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2455829118367584, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9743985498035157, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.955571684755366, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9842840932055843, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5764118532116888, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1943654665519312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.072866009067445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.647955907079283, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2780491488549472, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.42663313197885433, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6903870730565085, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7823200281615569, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.493568492847045, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5744611173260648, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2424751654545307, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.550172138157948, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6723905811408712, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7031623996494436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.517122083560207, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8377004035932216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06416366298668201, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.2128968826013615, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.830727759682169, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5153482583484159, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.041158674879166524, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0398658615238894, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2563836650097218, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6141718539155392, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6657659305522623, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4001198654395148, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4049338978226634, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4523862058740244, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.911431284943952, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.665789996841393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8433006878231702, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6453251335603654, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.704784781944146, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2698755575581193, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.8581469581165, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3578870801404697, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2880559653574256, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.122903205517175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.816614084138596, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6206432250284368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.33108687026945627, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6453251335603654, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6723905811408712, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.725033986514737, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.188425856313236, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.44110220206803186, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9640008451265696, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.109413167293819, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.047708160812659, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5153482583484159, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.041158674879166524, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4352312694235496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0039674339972688, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.34488412409946834, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.103798238300287, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6092026396676091, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0187870924977178, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4537747683392928, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.530758695705768, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6206432250284368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8396116441808763, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1653029741231824, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.455661625731092, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07962787285929868, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.427705229662519, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.22334669771294635, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2455829118367584, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0220395003482179, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.955571684755366, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4688893617670652, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.004463001078391149, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4322800241043647, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7932459313893103, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5997758464263652, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.4603129281040514, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6438817630458717, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0187870924977178, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.976337998857989, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.955571684755366, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6065260119713831, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2050805771174285, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5043744513598971, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6723905811408712, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7031623996494436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.507978147651261, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6548986367051353, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08434289828454232, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5861135647892332, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.816614084138596, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5153482583484159, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8523917703504642, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3011082277659052, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7932459313893103, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2566208846018427, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.8848486530406863, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0277586931260356, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7539608498542207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.976337998857989, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.955571684755366, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2100733775359105, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2050805771174285, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5811178320054311, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3511171291601736, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8887006823822305, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.570523819222078, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1062818100324716, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7539608498542207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.13812314261283398, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.743586722869894, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8613883484950894, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07752279896814596, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.06535212423552106, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7232040687602832, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.41142293848834394, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.895178051010961, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.48204603841634075, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0755159681810611, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9944516589578702, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.816614084138596, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6206432250284368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.33108687026945627, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4637983555807028, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4452903745943468, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8887006823822305, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8832112718296004, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6243284428464246, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7539608498542207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8623659089850201, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.891400518292194, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2181080206231494, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.37101520960080475, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1653029741231824, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5963942696818765, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9047037917985433, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.5033342844780977, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7562149512877836, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10546020123903614, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6241989655610243, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.856882379297007, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6206432250284368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.19984750945954158, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.06535212423552106, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6721591907390001, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5575281627388794, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.895178051010961, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8622571114646169, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.42836320222712276, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1895598451562044, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.038230034461721, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6206432250284368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3933002222872777, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6453251335603654, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0222986686072226, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7031623996494436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2780491488549472, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1062818100324716, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.34206968038742, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9786293129869671, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.890283030883244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3145748612892605, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5587962504045183, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6825106038866153, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.072866009067445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.45078061776736555, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2780491488549472, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.102272339751301, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0187870924977178, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.287503877701249, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.8965732421019, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7917267629021982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3933002222872777, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.06535212423552106, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.886907701331573, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8887006823822305, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.895178051010961, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3865602110668236, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7539608498542207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08442002836863272, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.08924425626341, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6206432250284368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.33108687026945627, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.550172138157948, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1920005906986106, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7031623996494436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2930275884621336, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.055784868944475, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06416366298668201, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5861135647892332, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.41292654717374133, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.574139731164306, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8523917703504642, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4078075895431392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3488064629667085, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2923521146165776, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2780491488549472, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1825117297723906, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.34206968038742, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7351607629339355, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.663342275757548, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3145748612892605, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8433006878231702, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6086589430665428, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7932459313893103, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3711901201571999, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.895178051010961, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5971821397863809, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0755159681810611, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6448930446959189, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.816614084138596, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6206432250284368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2050805771174285, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2716777658232115, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7932459313893103, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8887006823822305, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.0767020501891675, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.15374149824368089, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7539608498542207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.976337998857989, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.955571684755366, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7424616340120922, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2050805771174285, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0949905363362109, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0691012565607458, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6465945551481848, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.4603129281040514, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3988720412783907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07691747185979206, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9743985498035157, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.14253382302313122, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8121869740227434, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.041158674879166524, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4637983555807028, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3991157828342167, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8887006823822305, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.8848486530406863, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6153851671562777, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.919258893785515, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3934283711918818, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.891400518292194, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8613883484950894, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.37101520960080475, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1943654665519312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.662756279945194, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.647955907079283, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.1468280808589726, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2625043197082866, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0755159681810611, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3614931126373426, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.4272970205721505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7917267629021982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1948770311934482, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0074905111868226, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5963942696818765, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3095989000459395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.986135469458577, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2315927541744967, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2455829118367584, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.91504358758973, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.652495125445725, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.073166879991577, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.07386107867630387, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4637983555807028, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4452903745943468, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9916307256526324, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.8848486530406863, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0277586931260356, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30373558424907954, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8623659089850201, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.891400518292194, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8613883484950894, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38220154841700527, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0949905363362109, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2944652355604678, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6465945551481848, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.4603129281040514, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8377004035932216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.141589494586028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9068641132021362, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.530758695705768, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6127411803726681, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8523917703504642, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5266552467110046, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5304616653531486, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5620629716410961, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.445353639648372, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0277586931260356, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0462962332324364, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.994959142887011, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.833875410721988, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1114609718816766, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07752279896814596, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1653029741231824, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5963942696818765, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.27390714999835647, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.5033342844780977, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2315927541744967, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2455829118367584, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0220395003482179, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.955571684755366, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.22754398646510487, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.10495961165564593, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8892126408450389, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0222986686072226, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2698755575581193, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6165134095289084, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7796483411198831, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0187870924977178, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1895598451562044, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.8965732421019, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1431609946655492, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.004463001078391149, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.06535212423552106, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7232040687602832, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0700926503889566, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.895178051010961, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.27471774064270194, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.47649848175905907, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4537747683392928, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.816614084138596, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6206432250284368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1185981564870362, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0074905111868226, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8900547797188658, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6492480325241246, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4175894492638714, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8377004035932216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06416366298668201, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1059897166569184, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.816614084138596, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.859020894454491, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8523917703504642, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5254151078626585, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6498005858153273, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6465945551481848, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.4603129281040514, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3408056619467137, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0187870924977178, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.994959142887011, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.530758695705768, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4708373841884606, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9941205281466587, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4956415911951164, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5963942696818765, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7031623996494436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4102720456907067, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9680963934007771, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10546020123903614, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9743985498035157, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.911431284943952, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6206432250284368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.09123058699869957, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.06535212423552106, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3159311148413135, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.770984102326994, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2548507408173917, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.23684822663579233, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07126198037986398, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.651001955761131, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.891400518292194, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6206432250284368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2758969139196257, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8617214372467195, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.501814163906701, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.770984102326994, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2548507408173917, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.23684822663579233, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2455829118367584, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.364436818858001, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.955571684755366, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1114609718816766, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5867320016228951, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.045483922747307906, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7232040687602832, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8882213085189298, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.9201482810624784, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.46201092184026943, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0755159681810611, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4186464638239662, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.2095078645406545, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6206432250284368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.33108687026945627, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3011082277659052, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.072866009067445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.02049751556214585, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.4603129281040514, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2733702148353956, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0187870924977178, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.976337998857989, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.955571684755366, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1121530021458258, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.32847570716501806, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0074905111868226, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4452903745943468, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8887006823822305, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.8848486530406863, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.23684822663579233, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4149128376839939, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8623659089850201, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.988334219469934, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8298817580236699, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.34464412672971406, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5432499775784281, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.072866009067445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4483505448703942, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2780491488549472, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2625043197082866, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0755159681810611, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3614931126373426, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.4272970205721505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.0392750384019267, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6726835273085567, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 4
    created: 0
    members: [9900, 9901, 9902, 9903, 9904, 9905, 9907, 9908, 9909, 9910, 9912, 9913, 9914, 9915, 9916, 9917, 9918, 9919, 9920, 9921, 9922, 9923, 9924, 9925, 9926, 9927, 9928, 9929, 9930, 9931, 9933, 9934, 9935, 9936, 9937, 9938, 9939, 9940, 9941, 9942, 9943, 9944, 9945, 9946, 9947, 9948, 9949, 9950, 9951, 9952, 9953, 9954, 9955, 9956, 9957, 9958, 9959, 9960, 9961, 9962, 9963, 9964, 9965, 9966, 9967, 9968, 9969, 9970, 9971, 9972, 9973, 9974, 9975, 9976, 9978, 9979, 9980, 9982, 9983, 9984, 9985, 9986, 9987, 9988, 9989, 9990, 9991, 9992, 9993, 9994, 9995, 9996, 9997, 9998, 9999]
    representative:
      id: 9856
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.2311225948049724, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -3.2330145782512902, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.3095989000459395, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 3.1106401909112495, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.09016940137616825, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.46667695602134873, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.566810502185971, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -6.608985101205619, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.0929688130532396, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.15256548123436503, enabled: true}
  - id: 22
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9906, 9911, 9932, 9977, 9981]
    representative:
      id: 9906
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.0949905363362109, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.7089082172133705, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.757442029913024, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 3.4603129281040514, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.05075277679282664, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.0187870924977178, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.2621031429265615, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.5381816905718604, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.6127411803726681, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.041158674879166524, enabled: true}
champion:
  fitness: 10
  generation: 4
  genome:
    id: 493
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.43814808763268087, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3605418243693346, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6189272484363636, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.490175809755506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.15951781321916575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0561708945551731, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.24755807498588656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.534776983746891, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3892432118320865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1596216828660939, enabled: true}
history:
  - [0, 2.334545723355182, 0.04897728207509022, 0.2743223280935867, 0, 45, 1, 6, 10, 0]
  - [1, 6.733819442399488, 0.2665256775922738, 1.0808131902730744, 0, 110, 1, 6, 10, 0]
  - [2, 6.733819442399488, 0.4752666193840957, 1.2765149245229965, 0, 200, 1, 6, 10, 0]
  - [3, 8.599055673664616, 1.0891903787589374, 1.8546758862843684, 0, 395, 1, 6, 10, 0]
  - [4, 10, 1.3153097591602056, 2.1182310519132526, 0, 493, 2, 6, 10, 0]
  - [5, 10, 2.539338853868289, 2.740852608687102, 0, 500, 1, 6, 10, 0]
  - [6, 10, 2.3924696099178218, 2.563329596951484, 0, 600, 2, 6, 10, 0]
  - [7, 10, 1.721431894237449, 2.1115884360215387, 0, 700, 1, 6, 10, 0]
  - [8, 10, 1.6695777463530865, 2.260245826495339, 0, 800, 1, 6, 10, 0]
  - [9, 10, 1.9752538980942504, 2.4756323908840363, 0, 900, 1, 6, 10, 0]
  - [10, 10, 2.0051089083079128, 2.2965235706415665, 0, 1000, 1, 6, 10, 0]
  - [11, 10, 1.8410169326000458, 2.4483415610209853, 0, 1100, 2, 6, 10, 0]
  - [12, 10, 2.5071632959683954, 2.716548830659871, 0, 1200, 2, 6, 10, 0]
  - [13, 10, 2.1842205351768293, 2.701510563407702, 0, 1300, 2, 6, 10, 0]
  - [14, 10, 1.8321582459874524, 2.0414803234246257, 0, 1400, 2, 6, 10, 0]
  - [15, 10, 2.4184793326890515, 2.3105297833513707, 0, 1500, 3, 6, 10.01, 0.01]
  - [16, 10, 3.40909002212555, 3.3270475210974864, 0, 1600, 2, 6, 10.03, 0.02]
  - [17, 10, 3.405295505108596, 3.5944974379389283, 0, 1700, 1, 6, 10, 0]
  - [18, 10, 3.773733871190191, 3.6477202251975225, 0, 1800, 1, 6, 10, 0]
  - [19, 10, 3.820694853192982, 3.699600406408847, 0, 1900, 2, 6, 10.01, 0.01]
  - [20, 10, 4.001523831289146, 3.7281956798542635, 0, 2000, 2, 6, 10, 0]
  - [21, 10, 2.3589190801568236, 3.0811490901202467, 0, 2100, 2, 6, 10, 0]
  - [22, 10, 3.800494762059447, 3.583208481438889, 0, 2200, 2, 6, 10, 0]
  - [23, 10, 4.004575002787988, 3.8635103948179563, 0, 2300, 2, 6, 10, 0]
  - [24, 10, 3.6956717700139934, 3.280859121964859, 0, 2400, 1, 6, 10, 0]
  - [25, 10, 3.149556732522546, 3.5411192656217203, 0, 2500, 1, 6, 10, 0]
  - [26, 10, 2.974910238978182, 3.738635388074081, 0, 2600, 1, 6, 10, 0]
  - [27, 10, 3.3118239800017606, 3.67344753048852, 0, 2700, 1, 6, 10, 0]
  - [28, 10, 4.734247662915675, 4.080994799629695, 0, 2800, 1, 6, 10, 0]
  - [29, 10, 3.772993079886772, 3.7474662250373427, 0, 2900, 1, 6, 10, 0]
  - [30, 10, 3.6087280382839015, 3.853529497900632, 0, 3000, 1, 6, 10, 0]
  - [31, 10, 3.5377124923813654, 3.8638895468693413, 0, 3100, 1, 6, 10, 0]
  - [32, 10, 3.6191299696621377, 3.8661051328422085, 0, 3200, 1, 6, 10, 0]
  - [33, 10, 3.5443129324595923, 3.8416593030981074, 0, 3300, 2, 6, 10, 0]
  - [34, 10, 3.4891763254940686, 3.650632513014199, 0, 3400, 3, 6, 10, 0]
  - [35, 10, 2.9715372389601473, 3.470116046834362, 0, 3500, 1, 6, 10, 0]
  - [36, 10, 3.159887819009942, 3.4881380944591545, 0, 3600, 1, 6, 10, 0]
  - [37, 10, 3.7462799273360186, 3.5972558675556114, 0, 3700, 1, 6, 10, 0]
  - [38, 10, 3.9672235401707288, 3.911229247911185, 0, 3800, 1, 6, 10, 0]
  - [39, 10, 3.806598543175517, 3.5793781199223518, 0, 3900, 1, 6, 10, 0]
  - [40, 10, 4.062055619389164, 3.667356224114131, 0, 4000, 2, 6, 10, 0]
  - [41, 10, 4.559923663643075, 3.899991939589086, 0, 4100, 1, 6, 10, 0]
  - [42, 10, 3.612476003214267, 3.7011719787300024, 0, 4200, 2, 6, 10, 0]
  - [43, 10, 2.687510087063673, 3.0310381826907458, 0, 4300, 2, 6, 10.01, 0.01]
  - [44, 10, 3.3126128264119727, 3.7004469817458023, 0, 4400, 2, 6, 10, 0]
  - [45, 10, 3.3159163694919784, 3.5907883832989196, 0, 4500, 3, 6, 10, 0]
  - [46, 10, 4.061359417124225, 3.8513259132495845, 0, 4600, 2, 6, 10, 0]
  - [47, 10, 4.173079180080237, 4.108579147465889, 0, 4700, 1, 6, 10.01, 0.01]
  - [48, 10, 3.534040215947516, 3.7815408185006136, 0, 4800, 1, 6, 10, 0]
  - [49, 10, 4.0290711001243515, 4.205905235621348, 0, 4900, 2, 6, 10, 0]
  - [50, 10, 4.070142881184191, 4.0879022452555684, 0, 5000, 2, 6, 10, 0]
  - [51, 10, 3.893696523003127, 4.036461368930214, 0, 5100, 2, 6, 10, 0]
  - [52, 10, 3.485202090958455, 3.8155545327946814, 0, 5200, 1, 6, 10, 0]
  - [53, 10, 3.548624385196983, 3.732980480933301, 0, 5300, 1, 6, 10, 0]
  - [54, 10, 3.4369362955816523, 3.8787758790686357, 0, 5400, 1, 6, 10, 0]
  - [55, 10, 3.7555194838354176, 4.032144397083292, 0, 5500, 1, 6, 10, 0]
  - [56, 10, 4.0416737896923225, 4.273314926151716, 0, 5600, 1, 6, 10, 0]
  - [57, 10, 4.559154944619763, 4.213047760301282, 0, 5700, 2, 6, 10, 0]
  - [58, 10, 4.535649370274553, 4.26955725546777, 0, 5800, 3, 6, 10.01, 0.01]
  - [59, 10, 3.6376236404769866, 3.9342857299888245, 0, 5900, 2, 6, 10, 0]
  - [60, 10, 3.82436219477204, 3.8385337781236983, 0, 6000, 3, 6, 10, 0]
  - [61, 10, 3.780803527512134, 4.275786794802243, 0, 6100, 3, 6, 10, 0]
  - [62, 10, 5.659678027016415, 4.328748479095339, 0, 6200, 2, 6, 10, 0]
  - [63, 10, 3.4301526186885303, 3.8481697800723644, 0, 6300, 1, 6, 10, 0]
  - [64, 10, 3.8917736698228658, 4.3229310079858685, 0, 6400, 2, 6, 10, 0]
  - [65, 10, 5.141093801028295, 4.271543351410157, 0, 6500, 2, 6, 10, 0]
  - [66, 10, 4.79012839484964, 4.26977419512207, 0, 6600, 2, 6, 10, 0]
  - [67, 10, 5.651769344751353, 4.410485490681608, 0, 6700, 1, 6, 10.01, 0.01]
  - [68, 10, 5.479374969894684, 4.549223973177814, 0, 6800, 1, 6, 10, 0]
  - [69, 10, 5.35458112861601, 4.543803721501202, 0, 6900, 1, 6, 10, 0]
  - [70, 10, 5.192606829332916, 4.693842182641874, 0, 7000, 1, 6, 10, 0]
  - [71, 10, 5.5358102719148246, 4.6597564271815095, 0, 7100, 2, 6, 10, 0]
  - [72, 10, 4.269309551152998, 4.367219765754823, 0, 7200, 1, 6, 10, 0]
  - [73, 10, 5.195794754318241, 4.510796973700127, 0, 7300, 1, 6, 10, 0]
  - [74, 10, 5.372574462705151, 4.6685594123259895, 0, 7400, 1, 6, 10, 0]
  - [75, 10, 5.028239424761142, 4.5171668685529305, 0, 7500, 1, 6, 10, 0]
  - [76, 10, 6.113302174734145, 4.428123725855312, 0, 7600, 1, 6, 10, 0]
  - [77, 10, 5.706919501552903, 4.3085337701610085, 0, 7700, 1, 6, 10, 0]
  - [78, 10, 5.316968802176921, 4.57953204821866, 0, 7800, 2, 6, 10, 0]
  - [79, 10, 5.1907235230394315, 4.489984210028805, 0, 7900, 2, 6, 10, 0]
  - [80, 10, 4.774763305001312, 4.533747016537599, 0, 8000, 1, 6, 10, 0]
  - [81, 10, 4.405001836960737, 4.684062288546293, 0, 8100, 1, 6, 10, 0]
  - [82, 10, 4.372787793888135, 4.5711310700710746, 0, 8200, 1, 6, 10, 0]
  - [83, 10, 5.149755787655411, 4.53371710820577, 0, 8300, 1, 6, 10, 0]
  - [84, 10, 5.134402452294462, 4.5793748138274095, 0, 8400, 1, 6, 10, 0]
  - [85, 10, 5.687640920708872, 4.508987702985674, 0, 8500, 1, 6, 10, 0]
  - [86, 10, 4.918454804644533, 4.546176654278713, 0, 8600, 1, 6, 10, 0]
  - [87, 10, 4.535349974436209, 4.441472491984791, 0, 8700, 1, 6, 10, 0]
  - [88, 10, 5.807178246930451, 4.521874242990969, 0, 8800, 1, 6, 10, 0]
  - [89, 10, 4.748138055042084, 4.488409006991667, 0, 8900, 1, 6, 10, 0]
  - [90, 10, 4.548169729315806, 4.583112785602151, 0, 9000, 1, 6, 10, 0]
  - [91, 10, 4.169392924002576, 4.47567077066533, 0, 9100, 1, 6, 10.01, 0.01]
  - [92, 10, 4.468149606770336, 4.372120423733468, 0, 9200, 1, 6, 10, 0]
  - [93, 10, 5.565650805515368, 4.597847918702108, 0, 9300, 1, 6, 10, 0]
  - [94, 10, 4.841865653391114, 4.466600477764293, 0, 9400, 1, 6, 10, 0]
  - [95, 10, 5.408440582862641, 4.567815837119884, 0, 9500, 2, 6, 10, 0]
  - [96, 10, 4.160875426513942, 4.563864248741374, 0, 9600, 2, 6, 10, 0]
  - [97, 10, 5.529580061284214, 4.610851210259621, 0, 9700, 2, 6, 10, 0]
  - [98, 10, 4.373987119363125, 4.574482181963481, 0, 9800, 1, 6, 10, 0]
# checksum fnv1a64 4a14ab5d073424ad
