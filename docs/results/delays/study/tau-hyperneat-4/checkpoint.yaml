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

rng: 3116182509812177030 15598317791779545659 15370757746436567867 7859519676702338583 17161670656030752081 13280993164637234548 13677751451267745046 5946461205454543446 2650236801101138291 10157384159376535394 8118075832487481045 11859955382083304528 15359043196057603014 7159976576857297387 9417039455555071239 14194530807923353233 16420396819691190422 17810313927261398657 16492313771720499932 8990733070908219330 17333337452988129774 4505163494694773582 6948071516264556080 712742987224407806 4877149120081612847 17579525915098435474 9855322458381546275 652653405879335287 6928091112144140589 3391338238205046836 8165467800503703868 3591686772518090861 7564677012272490499 16643865081238110852 7295431319352413503 17332463761963588864 9810021116770102834 2272847783224382154 13235912611419387941 2769125545227915992 8154495648705977166 4727849629121009021 10115045781444415103 16615381193460088844 4463211635146536627 2772426452644793066 14616027370272900241 7295582062948613969 9400005392939571063 2852791371850294996 5288063854256421667 11041770132567593903 2577238323910745430 15919848886782500390 14797139486938446539 3207778625574191129 8656702045531505226 13841276436452152305 6566860499963096716 16363518805102110466 13397919465089239276 11113116374868862182 334915363091900823 203179690344930044 7967236188859264647 4691860871245917153 1250667382731387305 5494788854004718882 9370203769941749368 11340605504834134234 5976441914779735394 4982676089727439298 4921768393396282799 4360691668111865907 17543885323491353137 17167822535736100729 14670269475232658267 13725575577133851456 17595575261465333404 4708446064022229931 8951624228046085754 141030105545678847 1533019869548285234 1021387557415382007 7822259286012419232 16274725929956281502 15113223288491174009 1789301854149772025 16847436315586281229 6319822067182571007 7638638578494024180 13278415493173248011 17310846740804642504 2944277209487021782 12080523560712745412 7138247884210818077 7637983796961621164 7922255111293826381 14956597671866653625 6628297308116711964 5399871379921845327 3702487529557031443 2925811307448326926 1688463072214681043 4713430639541538354 4456762495123767668 11372304020408656652 8398153107428443230 8938332682090117241 3407994233697205650 10972044297374353591 4349138270288197368 9778950737655898680 12558334362838961791 6918566197743458171 6805080798414684679 8298074175520076211 16420723282170828038 9375531877100943695 11462460020358818093 12326453677736772296 7317928526711874461 18029625881903893661 12611830758491230569 1782523700382605874 14843878299035541395 11698561082967537234 16089868029661280134 10377887633487515736 3844011003038562745 1946551500087125173 17868357243045679148 13994350255066943260 9612714331205425971 5623690178921981145 5779202687407131400 10429963783410689140 7394177895005160212 6880157841567967360 1811433803935554479 17933161532378560013 3820701351240292177 16063134568070144707 11774041201324956949 11377433067413547221 10403452374115658166 2264158834540403766 18013064643689731179 5436908100615696334 1411374618814059567 7459325429421428845 10453583825907653064 10160955635574321313 1169503861641521952 11304797553441903431 10632546502135478456 12547516571755465581 3635421100789250057 9911781513044946990 13499217619901573317 3858720983823860161 364431777386109607 1730433502433790012 17589930257718700447 5084253248797151998 3852720764190232718 4622352128639063871 4645387582782615263 6573148419822627996 9228938277554468866 5156839139144221340 11481384190417192953 244914056619068894 15703489091538802036 18205111114992391337 4166221500129249446 13906532336957638542 17400917661338698753 17392328640060596903 13152624463951126792 11939553776448203921 10938899782935252923 10381245690621019250 7864528417495480760 8258778715429596746 11486768537690777651 7450062710880580972 2799256469281749096 11515633382044085345 17956423449082400974 6385883449164403062 7897387004707852222 3734518577599558328 11812862961309621233 1433177573194619247 9935621991376815984 10313152410403753911 17608084100605515024 3032790346406398955 4512720951254785234 11814204356437931181 11130082061418195822 9229635156165310385 6014324313077601616 12297370187901795123 11071016333899839745 14159178366574310297 16208294489097264636 16725977699607828176 6942274892425594315 7406620355067860328 2201019063160937301 5291802784097901721 10461346777782158153 4963971796279328081 13701544024038979063 14124391659439860779 11868850147725655437 860376143349680764 10491704305552105934 7792719378564411642 6384696014008056970 15476979395992377388 17912366337010929029 5212618247875579665 17795936080795813899 10632114839971620331 13380020562924295828 17433581579989576621 16718308354024796503 12984805653543981845 14449744775057203170 12956115469346181961 4981763639290315019 14380567143729931072 18340536547903138850 15915160439242771343 227236673705043595 12333883099421171389 13917554676072938426 456270286087083528 8799616500647980620 6967961687898933729 16936474701430042203 11005933724641091225 4947527679187401986 14065319441226097887 5256371332030570757 14749240633293292876 10671055241334871454 17487742130978320607 13685146636323341819 3591124769240645922 5840374480307238579 16825990403344425711 7883813633715550738 14085276863905235332 10903345110518635921 2224954054238474034 17111007859036085406 12914537955086085689 5134508451396290358 11577938973923106342 6870380719561236279 14032420426489602714 1253059018083743846 10365994295948590568 13030932649919976364 1411768491159009196 3394845121848961802 11014876051654131678 5806644623383648161 13755498340856161402 17755883278072521679 17195152782061575554 2375513203397737131 14851406901768192917 13590110984075841218 9615238743675476063 7849633995835507036 4841739831683845536 7761058813451138007 1618594287134640335 8640571247482475574 7516745105590951592 7378724697735146986 11556344735112087408 10612227447291038279 9570171123442447978 17062268459286848760 8420373075528076574 12832033296898094718 3331086889167918257 7193104301304850872 9142029389283649370 11512950383782881560 18187144343353396990 15629229397198718567 185537517763965220 2627035882589174485 17684807466530168708 8209337688003091518 3337981253655598216 1387322390206377127 10884368080161609919 14803105954122467001 7234618789238632195 5039805623836411078 5005252147318190383 12365361603591338014 16542423141302863187 11177317086282814715 26
next_genome_id: 10100
next_species_id: 170
threshold: 6
innovations:
  next_node: 17
  next_innovation: 36
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 15, 32], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 9, 20], [1, 10, 22], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 11, 24], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 12, 26], [3, 13, 28], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 14, 30], [4, 16, 34], [9, 7, 21], [10, 6, 23], [11, 7, 25], [12, 8, 27], [13, 5, 29], [14, 5, 31], [15, 6, 33], [16, 8, 35]]
  splits: [[0, 6, 15], [1, 6, 10], [1, 7, 9], [2, 7, 11], [3, 5, 13], [3, 8, 12], [4, 5, 14], [4, 8, 16]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7887642525541885, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9950212937329104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1277710203403812, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3818534245679551, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.944117499585614, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8652019997389073, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6112564896325794, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.44963866323615886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5117089108981134, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1207682264088064, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5700911943091467, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8143918625262504, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8729985849485028, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.74694334125692, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3523291680482465, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.060798021783315, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.171534239014579, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 4.532727548025019, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.238595167224233, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7064553391725914, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7887642525541885, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9950212937329104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1277710203403812, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1563333861096643, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6037619787587187, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6005964120333248, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1828068218755325, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.44963866323615886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5117089108981134, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1207682264088064, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5700911943091467, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8143918625262504, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4418265015445446, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.74694334125692, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3523291680482465, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1039395068634796, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.8816581855745134, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 4.532727548025019, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.730268194578513, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7064553391725914, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7091930675966527, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0669391878571106, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9098362611585712, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3014206511172076, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.131900513920903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1522045386551645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6112564896325794, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.44963866323615886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5117089108981134, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6954185833911669, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5700911943091467, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.551967830144568, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9980833156999867, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.034510961464492, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3523291680482465, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0236111307397544, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.8816581855745134, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.942637710904437, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.034271273174992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.4534573620983626, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.389886586115896, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9950212937329104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1622743050723319, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9242687150275322, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.5471638305877393, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1522045386551645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.817777608070502, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5574132699705348, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9815828934044435, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.0033669460010630203, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0242754107225194, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.655186264280416, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9980833156999867, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.034510961464492, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3523291680482465, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9367819614616665, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.8816581855745134, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.942637710904437, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6982597730629236, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8003744497903078, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.389886586115896, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5793913130200371, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.998949940301409, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3508689836863366, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.773897565722147, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8294636047233056, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6112564896325794, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7582583695732776, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9815828934044435, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5263128146605227, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.65228445411707, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5721449925433797, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.040837077016023904, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.7006624807078508, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3523291680482465, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9367819614616665, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.8816581855745134, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.6566312797685745, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6982597730629236, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7064553391725914, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6811299940442, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9950212937329104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8046514914706862, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6255668867957973, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.329848746659631, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8331286648060414, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6112564896325794, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.44963866323615886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1509155162614078, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8615900785324617, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5700911943091467, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9881477454162759, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8729985849485028, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.644840105603825, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5985804134486394, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.07669153017373276, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.78705988262561, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.5522905139136873, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1054899250432668, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7064553391725914, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0561928786617971, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9950212937329104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4782689825099298, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3014206511172076, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5801700292465397, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1522045386551645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9445512532166325, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.08868902315381022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1787452600383688, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.684202880590478, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.31094265984114355, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3430151233379244, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.10572635562135302, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.6356656997606307, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5689829333895893, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9367819614616665, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.171534239014579, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.1573075106324193, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0919722509583574, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2975620670430221, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.389886586115896, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4342931456700503, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.592015797639606, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2716415095615373, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.944117499585614, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.377052702422916, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6112564896325794, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8916064492236737, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5117089108981134, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7955214314085124, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5700911943091467, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8143918625262504, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8729985849485028, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.6356656997606307, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3523291680482465, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.060798021783315, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.7994679109267526, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 4.532727548025019, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.238595167224233, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0508591937327596, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.389886586115896, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9950212937329104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9098362611585712, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3014206511172076, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.131900513920903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1522045386551645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6112564896325794, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.44963866323615886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9799885461050435, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1207682264088064, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5700911943091467, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3430151233379244, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8729985849485028, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.034510961464492, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3523291680482465, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9367819614616665, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.03439797162938385, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.942637710904437, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.034271273174992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7064553391725914, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7803417873605905, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6592885916568805, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.998949940301409, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9242687150275322, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.5471638305877393, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9527941865482129, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6112564896325794, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.08868902315381022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8346896989605014, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.887773930926447, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5700911943091467, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6451934255625575, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8729985849485028, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.1827807680673437, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.392694167783606, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9367819614616665, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9404020314051609, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.5522905139136873, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1054899250432668, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7064553391725914, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0523288751284072, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9950212937329104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8046514914706862, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4575840502710064, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.329848746659631, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8331286648060414, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6112564896325794, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.08868902315381022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.419360963266858, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.887773930926447, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6659250600545932, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6451934255625575, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8729985849485028, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8127904502258543, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5985804134486394, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.07669153017373276, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.171534239014579, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.5522905139136873, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1054899250432668, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.653177075524144, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1908626463153944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9950212937329104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9358739838200166, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9242687150275322, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.3645895997485153, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1522045386551645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6112564896325794, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4884269416546585, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9815828934044435, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.0033669460010630203, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5700911943091467, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6451934255625575, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8729985849485028, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.171973879453831, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5985804134486394, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.07669153017373276, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.347292905662956, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.5522905139136873, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.38744416592128594, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7064553391725914, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7887642525541885, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9013576347222801, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1277710203403812, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1741841590155926, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.944117499585614, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8652019997389073, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6112564896325794, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.44963866323615886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7504758701362297, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7042838280748444, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.974352727734027, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3430151233379244, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6620415880795454, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.6356656997606307, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3523291680482465, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.060798021783315, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.171534239014579, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.22151175946400659, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.223228664447543, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2800008019947142, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.389886586115896, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9950212937329104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.998949940301409, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3014206511172076, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.5471638305877393, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1522045386551645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6112564896325794, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1600427503020101, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1787452600383688, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.0033669460010630203, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0242754107225194, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5721449925433797, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9980833156999867, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.034510961464492, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.2264026124838336, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.20454880967533984, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.8816581855745134, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.6566312797685745, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6717649644390618, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2975620670430221, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.389886586115896, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9950212937329104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1622743050723319, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4575840502710064, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.40744025678574, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.39164803272953597, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9445512532166325, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.08868902315381022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.419360963266858, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0322914106082188, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5700911943091467, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.013306781825876524, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9980833156999867, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5511909163549524, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3523291680482465, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.07669153017373276, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.7998041664895355, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.4220043703639855, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1054899250432668, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1280808465436343, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.389886586115896, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6592554337902135, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1277710203403812, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3014206511172076, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.131900513920903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1522045386551645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6112564896325794, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.44963866323615886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2326801737871218, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1898995576596543, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8813596452025063, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3430151233379244, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8729985849485028, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.74694334125692, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3027922491877915, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.060798021783315, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.171534239014579, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 4.532727548025019, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7442811862786691, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7064553391725914, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.015437794944078, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9950212937329104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8046514914706862, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13944618483807508, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.5471638305877393, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9908827951337099, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7773729783491226, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3017715835051936, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2997082634816778, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.0033669460010630203, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0242754107225194, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5721449925433797, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8729985849485028, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.590185012210958, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5985804134486394, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.19811584335083143, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.0580058006287487, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.9953003053060376, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1054899250432668, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7064553391725914, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4567791197185163, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9950212937329104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6788658256757113, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5373099997165047, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.5471638305877393, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1522045386551645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.559303079350734, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.44963866323615886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.47012927486988587, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.0033669460010630203, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0242754107225194, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.068942629536702, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8689099158155211, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6222968896162735, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3523291680482465, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9367819614616665, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.169234767774274, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.6031977426910853, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.079401193218763, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7064553391725914, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.389886586115896, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8131816240203923, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.998949940301409, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9242687150275322, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.131900513920903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0426485440689954, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9445512532166325, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5574132699705348, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1787452600383688, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6954185833911669, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5700911943091467, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5721449925433797, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9215980705270306, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.034510961464492, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3523291680482465, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9367819614616665, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.8816581855745134, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.942637710904437, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6982597730629236, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.2081972859997334, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7887642525541885, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9950212937329104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1277710203403812, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3014206511172076, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.944117499585614, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8652019997389073, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6112564896325794, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.44963866323615886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5117089108981134, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1207682264088064, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5700911943091467, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8143918625262504, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8729985849485028, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.208690296239868, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3523291680482465, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.060798021783315, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.8816581855745134, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 4.532727548025019, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1561333203499884, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7064553391725914, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.389886586115896, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.495851779444176, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1622743050723319, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4575840502710064, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.001953638735744, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1522045386551645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9445512532166325, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.08868902315381022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5239441016616422, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2184099076073451, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5700911943091467, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.030339711247018, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9980833156999867, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.034510961464492, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3523291680482465, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9367819614616665, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.350121390111079, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.942637710904437, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9849711754234552, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1280808465436343, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.389886586115896, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9950212937329104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1277710203403812, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1563333861096643, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.5471638305877393, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1522045386551645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1828068218755325, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0906950647957983, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5117089108981134, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6061879350960029, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1024969721597637, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3430151233379244, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.63407486453317, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.739661865466339, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.769220145333695, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5150209808201995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.8816581855745134, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.1573075106324193, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.730268194578513, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2800008019947142, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6900802945054305, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6541438869265268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1622743050723319, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6040168757543155, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.131900513920903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22409150458969063, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9445512532166325, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.18734674805636226, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.599570181625729, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6954185833911669, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5700911943091467, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3430151233379244, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2699453962514737, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.034510961464492, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3523291680482465, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9367819614616665, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.8816581855745134, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.942637710904437, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.034271273174992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2975620670430221, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2756259055832397, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9950212937329104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.76678672936258, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3014206511172076, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.5471638305877393, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1522045386551645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6112564896325794, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5574132699705348, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1787452600383688, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9873560962764198, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5700911943091467, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5721449925433797, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9980833156999867, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.1827807680673437, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3523291680482465, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9367819614616665, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.917268006084036, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.942637710904437, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.034271273174992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2975620670430221, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.389886586115896, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9950212937329104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2472447630570254, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1563333861096643, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.329848746659631, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1522045386551645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1828068218755325, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.44963866323615886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.419360963266858, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.887773930926447, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0242754107225194, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3430151233379244, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4418265015445446, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.590185012210958, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5985804134486394, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9367819614616665, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.8816581855745134, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.5522905139136873, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1026444256571113, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1280808465436343, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.237819129792865, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9950212937329104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.27754707280447377, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4575840502710064, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.329848746659631, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.40454263157037407, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7060877113148967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.08868902315381022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.419360963266858, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.887773930926447, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5700911943091467, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3228123717858061, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8729985849485028, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.590185012210958, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5985804134486394, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.07669153017373276, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.171534239014579, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.943965177976602, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1054899250432668, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7443886885142732, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.389886586115896, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9013576347222801, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.19770729609354, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2812974724063038, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.566784341104649, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.024395076970220364, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1828068218755325, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.44963866323615886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1048457509382563, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1207682264088064, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.885077651344701, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3430151233379244, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4418265015445446, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.6356656997606307, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3523291680482465, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2806055713967615, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.8816581855745134, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.1573075106324193, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.223228664447543, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7064553391725914, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.389886586115896, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9950212937329104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1622743050723319, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3014206511172076, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.590704811635381, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1522045386551645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.605486167692539, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5574132699705348, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1787452600383688, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.696585813659032, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4372946673668778, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8189591648872447, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4892409829572992, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.034510961464492, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3523291680482465, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9367819614616665, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.8816581855745134, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.942637710904437, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.034271273174992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2975620670430221, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.389886586115896, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9950212937329104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7450616456482361, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2716415095615373, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.9216274449616213, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8628141131181357, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6112564896325794, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.08868902315381022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4499304418914859, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7955214314085124, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5700911943091467, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.7739735001208123, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6620415880795454, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.6356656997606307, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5689829333895893, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2806055713967615, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.171534239014579, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.20593699930563, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6982597730629236, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2800008019947142, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.389886586115896, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9950212937329104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9098362611585712, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4430304013714307, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.131900513920903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1522045386551645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6112564896325794, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.44963866323615886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5117089108981134, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1207682264088064, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5123119678489538, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7952991799886434, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1357366173198626, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.439894500408904, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.1267118211608063, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9367819614616665, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.8816581855745134, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.942637710904437, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.034271273174992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7064553391725914, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1577617480567708, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0685151879496302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8046514914706862, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.154324389111509, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.5757793154390223, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1522045386551645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6112564896325794, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.08868902315381022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.419360963266858, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.34309942156938533, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5700911943091467, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6451934255625575, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3618983426801055, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.567277886447666, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.8226495517867525, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2806055713967615, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.171534239014579, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 4.259863591022055, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3639857379016431, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2800008019947142, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.389886586115896, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9013576347222801, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9098362611585712, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2716415095615373, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.842569988531796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1522045386551645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7710712789260596, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.08868902315381022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5117089108981134, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7955214314085124, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4123542698328424, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3430151233379244, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8729985849485028, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.7424052863734025, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.6017380431581594, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.6349104628318847, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.171534239014579, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.942637710904437, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.223228664447543, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.354156595163214, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0523288751284072, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9950212937329104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8046514914706862, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4575840502710064, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.329848746659631, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8331286648060414, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6112564896325794, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.08868902315381022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.419360963266858, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8683093071527285, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5700911943091467, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6451934255625575, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8729985849485028, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.590185012210958, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.782205060193927, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.07669153017373276, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.171534239014579, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.5522905139136873, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1054899250432668, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1280808465436343, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
      - {id: 16, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.389886586115896, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.069139544806032, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2472447630570254, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1563333861096643, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.996574879958351, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1522045386551645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1828068218755325, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2549900301563044, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5117089108981134, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1207682264088064, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0242754107225194, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3430151233379244, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4418265015445446, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.1827807680673437, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6889968421969077, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9367819614616665, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.8816581855745134, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.6566312797685745, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.730268194578513, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7064553391725914, enabled: false}
      - {innovation: 34, source: 4, target: 16, weight: 1, enabled: true}
      - {innovation: 35, source: 16, target: 8, weight: -1.7064553391725914, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.389886586115896, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9950212937329104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2472447630570254, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9242687150275322, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.5471638305877393, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1522045386551645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1828068218755325, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.44963866323615886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9815828934044435, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1207682264088064, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0242754107225194, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3430151233379244, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4418265015445446, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.1827807680673437, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.974523174073078, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.942992656827124, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.8816581855745134, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.6566312797685745, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6982597730629236, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1225356612840671, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.389886586115896, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9950212937329104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8046514914706862, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4575840502710064, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.329848746659631, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4849096364920158, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6112564896325794, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.08868902315381022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.419360963266858, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.887773930926447, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5700911943091467, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3430151233379244, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8729985849485028, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.590185012210958, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3523291680482465, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9367819614616665, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.171534239014579, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.5522905139136873, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.034271273174992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9934037260614171, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1819742514678766, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7983247747639927, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2472447630570254, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1563333861096643, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.131900513920903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6153802851860947, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5351520157671406, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.44963866323615886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5117089108981134, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1207682264088064, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0713398230338016, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.9536318636250336, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8729985849485028, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.1827807680673437, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3523291680482465, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9367819614616665, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.961449495188121, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 4.2023295404617125, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1736329629878373, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7064553391725914, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1220190279070477, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9950212937329104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2367569569630339, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9242687150275322, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.5471638305877393, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1522045386551645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6112564896325794, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.44963866323615886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9815828934044435, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.0033669460010630203, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0242754107225194, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5721449925433797, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8729985849485028, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.1827807680673437, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.084938817341529, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.29442047277486716, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.8816581855745134, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.6566312797685745, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6982597730629236, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7064553391725914, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7887642525541885, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9950212937329104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9248171342696085, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3818534245679551, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.944117499585614, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1522045386551645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.750796199831416, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.44963866323615886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5117089108981134, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1207682264088064, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5700911943091467, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3430151233379244, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8729985849485028, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.1827807680673437, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3523291680482465, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8716661109468328, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.8816581855745134, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.6566312797685745, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.730268194578513, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7064553391725914, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0523288751284072, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9950212937329104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8046514914706862, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4575840502710064, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.329848746659631, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8331286648060414, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3855818210866597, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.08868902315381022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.419360963266858, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.887773930926447, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5700911943091467, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6451934255625575, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8729985849485028, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.590185012210958, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5985804134486394, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.07669153017373276, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.171534239014579, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.5522905139136873, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1054899250432668, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1280808465436343, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.389886586115896, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9950212937329104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1622743050723319, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4575840502710064, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.1116475672392, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.25030157828889854, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8745736746149348, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.08868902315381022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.171322553087967, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6954185833911669, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.3888998418870906, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3430151233379244, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.037343866778528634, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.590185012210958, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7112395257536326, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.07669153017373276, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.8816581855745134, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.5522905139136873, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1054899250432668, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1280808465436343, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.389886586115896, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9950212937329104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1622743050723319, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3014206511172076, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.307941321744757, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1522045386551645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9445512532166325, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5574132699705348, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1787452600383688, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6902347440170947, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5700911943091467, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.803188609868465, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9980833156999867, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.034510961464492, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.6565491194269732, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9367819614616665, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.8816581855745134, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.942637710904437, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.034271273174992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2975620670430221, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6491621493034843, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8327106962441461, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3606063189412598, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.49090067199736104, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.373677058066975, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7496566644105298, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.533878050811696, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.499989876847436, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9871618917467125, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.670581227116009, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7641451623616091, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2131475012745327, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.358853602253136, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.7771715165437882, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2038033408174296, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8472441203409341, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5581097154505472, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.942637710904437, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4512521489915384, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.1718210079703666, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6491621493034843, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3779691137353725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0575793077923605, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3044881791686596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1928092124182283, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6003422158536603, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.54828926165305, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5444149129872162, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4698810932961903, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.10075789123173, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7641451623616091, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.46132408636633837, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.358853602253136, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.7771715165437882, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.613814221690053, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6948547504608702, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.45864063394289256, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.4195317581007902, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8453628806956677, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.2926791510937874, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6491621493034843, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2242824298599402, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9098362611585712, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2876874459081826, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.017351099125455, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7496566644105298, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9025588771855881, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2527534696074278, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5117089108981134, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1207682264088064, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5700911943091467, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2131475012745327, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.358853602253136, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.055410095959667, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3523291680482465, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9719786279133111, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0811907089607926, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.942637710904437, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8453628806956677, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.2723280334605915, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6491621493034843, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9217409142860096, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3606063189412598, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7451207674018265, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.373677058066975, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6860156739798859, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9423624985382695, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3134466025702172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4698810932961903, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.196172345668647, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7641451623616091, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2131475012745327, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.358853602253136, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.47389950534777103, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.613814221690053, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9719786279133111, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5581097154505472, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.942637710904437, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8453628806956677, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.3540475175681945, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2865897921668117, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0909620257556707, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.259017109497527, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.39111604136270883, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6330578180303754, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9468471434426963, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8835762573247685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7359860970518679, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4698810932961903, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9492150800222086, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.46040834170470013, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9547205639398375, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.358853602253136, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.701464199826679, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.1638917384566323, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7069951162922388, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1214940370656241, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.942637710904437, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.429271351678497, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.5072232494912416, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.187841053563182, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0909620257556707, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3606063189412598, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.059790886926200715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6059748059634416, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6711596543445482, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0330493994897352, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.499989876847436, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1583462123905352, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7369985190692434, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7641451623616091, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8632457200193531, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8805712334394042, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.440385776113081, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7234595553289778, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5173845486099586, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.19780097470760533, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.942637710904437, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.429271351678497, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.5072232494912416, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6491621493034843, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0909620257556707, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3606063189412598, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3044881791686596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.373677058066975, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7496566644105298, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1697999705130957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3134466025702172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4698810932961903, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4201061404509228, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4739370402541665, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2131475012745327, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.358853602253136, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.7771715165437882, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7913495283253211, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9948476486651671, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5581097154505472, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.942637710904437, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8642800757026867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.1718210079703666, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6491621493034843, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0909620257556707, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3606063189412598, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2407452793196247, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.127062583822458, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1288196863354194, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.989851621335332, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3134466025702172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4698810932961903, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.077406606927846, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0274862798800242, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.34190812642664, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9515478511497295, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.0485098520568785, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6805498254357754, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8472441203409341, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5581097154505472, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.5973084529455144, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.095110770287493, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.5616609030091144, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.44782680720275414, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9961600266552286, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3606063189412598, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.39111604136270883, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.373677058066975, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7496566644105298, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0330493994897352, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.499989876847436, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.08228109857459019, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7369985190692434, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7641451623616091, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8632457200193531, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9352466425534878, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.440385776113081, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.1913155192500993, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5173845486099586, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5581097154505472, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.942637710904437, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.429271351678497, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.5171794064380064, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5756408451543549, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8741940425437933, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6655633156223335, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.15734230049680778, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.373677058066975, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7496566644105298, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0330493994897352, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.499989876847436, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4698810932961903, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.547480016863827, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.257188784968641, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8632457200193531, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.126462597299, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.440385776113081, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.613814221690053, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.733815164188353, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5581097154505472, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.942637710904437, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.588063314796361, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.1718210079703666, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7602150972447146, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8741940425437933, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3606063189412598, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3044881791686596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.373677058066975, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7496566644105298, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5112403727129755, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0465077582422584, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4698810932961903, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.196172345668647, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6621955228129124, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2131475012745327, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.039139573081991, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.7771715165437882, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7324848669097415, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9719786279133111, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5581097154505472, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.3348055600084874, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8453628806956677, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.2915751438151606, enabled: true}
  - id: 10053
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
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6491621493034843, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3287779415118564, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3606063189412598, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3044881791686596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.373677058066975, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7496566644105298, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.4044198581082323, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3134466025702172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4698810932961903, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.211569112955598, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.9657965085125668, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2666239963605319, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2643209936442565, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.4111903378081267, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7913495283253211, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8472441203409341, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.26951306917162476, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.942637710904437, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8453628806956677, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.4948332265090167, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.22610925536954657, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.081532752337794, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4572120752586826, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3044881791686596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.373677058066975, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7496566644105298, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5946515708231273, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5444149129872162, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07399877010902378, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9844037730520507, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7641451623616091, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7780419395128122, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.358853602253136, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.7771715165437882, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8839044984795421, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8472441203409341, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5581097154505472, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.942637710904437, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8453628806956677, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.1718210079703666, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.22610925536954657, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7741659993527679, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3606063189412598, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3044881791686596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.12627173221064436, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7496566644105298, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7579131373307028, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5444149129872162, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8654329158755438, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0900968382427045, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3410046596275313, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2131475012745327, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.1503419779804265, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.7771715165437882, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8839044984795421, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8472441203409341, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5581097154505472, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.942637710904437, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8453628806956677, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.562040101864372, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1446538979873312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3779691137353725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4752896765636998, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3044881791686596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.373677058066975, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7496566644105298, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9025588771855881, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3134466025702172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8654329158755438, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1455104918917405, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7641451623616091, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2131475012745327, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.358853602253136, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.7771715165437882, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.798060471344597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8472441203409341, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.42956881128134816, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 4.072731710567425, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8453628806956677, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.1718210079703666, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6491621493034843, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0909620257556707, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3606063189412598, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3044881791686596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6917309553641953, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7496566644105298, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1177840581384364, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8561614199756153, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4698810932961903, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.167531796106659, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1571236564478427, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2131475012745327, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.052577742011245876, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.3115500827242688, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.48513787989254, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9719786279133111, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5581097154505472, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.942637710904437, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4512521489915384, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.1718210079703666, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.22610925536954657, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3779691137353725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2522357133912227, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09900127900795924, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.553687676105364, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7496566644105298, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1697999705130957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5444149129872162, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8654329158755438, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1455104918917405, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2882147462826394, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3254770533921834, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.358853602253136, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.9470965513395213, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7800281700981317, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8472441203409341, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5464985746714899, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.942637710904437, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8453628806956677, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.231437298824328, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6491621493034843, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0909620257556707, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3606063189412598, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7687795542286096, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.518219592170473, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7496566644105298, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1697999705130957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.499989876847436, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1583462123905352, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.6175458868426427, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7641451623616091, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8632457200193531, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.599801411615075, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.7771715165437882, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8839044984795421, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5173845486099586, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6230794022314732, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.942637710904437, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8453628806956677, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.1718210079703666, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3856567112813779, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0909620257556707, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.212847654291978, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7055875412337066, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9549168928572125, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7806043663142468, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9878581957776227, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.499989876847436, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.36448760250871914, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7369985190692434, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2781557894607287, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2083940017880714, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.358853602253136, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.7771715165437882, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8839044984795421, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5173845486099586, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5581097154505472, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.09011290301967834, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4512521489915384, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.5072232494912416, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.22610925536954657, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3779691137353725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3606063189412598, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.49090067199736104, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.373677058066975, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7496566644105298, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4723364591479786, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7561836488559217, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5533418333539661, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1455104918917405, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6433901342331434, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2131475012745327, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.358853602253136, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.7771715165437882, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8839044984795421, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8472441203409341, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5581097154505472, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.942637710904437, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8453628806956677, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.1718210079703666, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.00904026100349109, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.439934330391485, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3606063189412598, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.023764671673471294, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.373677058066975, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7496566644105298, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7241924829731251, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7144459637858014, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2787450707344274, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.991517771170094, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8132892336209043, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5225472148219692, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.358853602253136, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.7771715165437882, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8839044984795421, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8472441203409341, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5581097154505472, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 4.11505562627299, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8453628806956677, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.6444663077108843, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6491621493034843, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0909620257556707, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.35265824375292, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3044881791686596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.585920602287164, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7496566644105298, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1697999705130957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3134466025702172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4698810932961903, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.03691438818898, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7641451623616091, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8992362619282497, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.358853602253136, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.7771715165437882, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7913495283253211, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8472441203409341, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5581097154505472, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11097827195542509, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9713325532170591, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.1718210079703666, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.18162733351163896, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0909620257556707, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3606063189412598, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.49090067199736104, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8312829680099216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9468471434426963, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8835762573247685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8561614199756153, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4698810932961903, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.167531796106659, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0274862798800242, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4285116024682039, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6062259055441293, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.1768666645965586, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6805498254357754, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.03527533049068, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5581097154505472, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.942637710904437, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4512521489915384, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.1718210079703666, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6491621493034843, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3779691137353725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3606063189412598, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4126925813384373, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.373677058066975, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7432007523392136, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1697999705130957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3134466025702172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4698810932961903, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.222492386060063, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7641451623616091, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2131475012745327, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.358853602253136, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.7771715165437882, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.169698100166072, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8472441203409341, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5581097154505472, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 4.481376167469415, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1773070714760268, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.1718210079703666, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0258554111423825, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1974809486590752, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3606063189412598, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.008890235937505597, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.373677058066975, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9468471434426963, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8835762573247685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3440383281562924, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4698810932961903, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.167531796106659, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0274862798800242, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4285116024682039, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6062259055441293, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.3115500827242688, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5064376754137214, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7069951162922388, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5581097154505472, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.942637710904437, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4512521489915384, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.1718210079703666, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8937561557701468, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.450774497553011, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0560076841721693, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.20956768308979556, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.499229945007117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4866443834344564, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0692163410834636, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0633451851427456, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7586701202406159, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4963336234633958, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1955752082501494, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3095970741800569, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2330535376198541, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.898622526464523, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0750500262472285, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9807991804517053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.02683167669891, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.41757591261368154, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8554051543698025, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.388090054410245, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8937561557701468, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.450774497553011, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4567930265240986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.20956768308979556, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.229469414680336, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4866443834344564, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8642005474958265, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0633451851427456, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7586701202406159, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4963336234633958, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.620159310612582, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.844885120526921, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2330535376198541, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -5.153584451546356, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5191705867593113, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9807991804517053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.02683167669891, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.41757591261368154, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8554051543698025, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.388090054410245, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8937561557701468, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.947735742220101, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0560076841721693, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8897257046599124, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.4674199670845045, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4866443834344564, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0692163410834636, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0633451851427456, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7586701202406159, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2913405311327701, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1955752082501494, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3095970741800569, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2330535376198541, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.898622526464523, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0750500262472285, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9807991804517053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.02683167669891, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1738441949192882, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8554051543698025, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.388090054410245, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8344196964219877, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2618172854868566, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0560076841721693, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.20956768308979556, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.499229945007117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4866443834344564, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0692163410834636, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0633451851427456, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7586701202406159, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.39713965064750245, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1955752082501494, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3095970741800569, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2330535376198541, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.898622526464523, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8478946001574774, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1274463554758123, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.02683167669891, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.41757591261368154, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8554051543698025, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.388090054410245, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4017650231334828, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.443214332305905, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7832342742782209, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0719528293120466, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.822127420139454, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07077909759933776, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.253423805473965, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9084559382291537, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7586701202406159, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1520247024629395, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1955752082501494, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3095970741800569, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.603051383168772, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.10001973707684, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8196320525995038, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6239801830668851, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.4881233141234222, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2600051501249585, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7555673338042503, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.413884282486065, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8937561557701468, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.450774497553011, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0560076841721693, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.20956768308979556, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.499229945007117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4866443834344564, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0692163410834636, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0633451851427456, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7586701202406159, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.12738052048521115, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1955752082501494, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3095970741800569, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2330535376198541, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.898622526464523, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7992931994494407, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9807991804517053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.02683167669891, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.41757591261368154, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8554051543698025, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.388090054410245, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.780036676791546, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.450774497553011, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6619146700166929, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.20956768308979556, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.5770565010303725, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3799085018292188, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.10369326503382825, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9084559382291537, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7586701202406159, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1520247024629395, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1955752082501494, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3095970741800569, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2330535376198541, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.93790880274138, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0750500262472285, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9807991804517053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.02683167669891, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.41757591261368154, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9125256103044216, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3899469550391068, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8937561557701468, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.450774497553011, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6157623713970413, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.20956768308979556, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.499229945007117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4866443834344564, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0692163410834636, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.001967575114602, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7586701202406159, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4963336234633958, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1955752082501494, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3095970741800569, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5488682787279227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.74804053777105, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0750500262472285, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9807991804517053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.02683167669891, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.41757591261368154, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8554051543698025, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.388090054410245, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.780036676791546, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1734420891556017, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6619146700166929, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.20956768308979556, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.541913218831272, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.12204655987212698, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3787347305122877, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5281060668787056, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7586701202406159, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1520247024629395, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.021535918123084, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2678985630631909, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2330535376198541, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.898622526464523, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0750500262472285, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9807991804517053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.02683167669891, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.697525708027001, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8554051543698025, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.9978553117946407, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.780036676791546, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.450774497553011, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6619146700166929, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.20956768308979556, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.440408512314295, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6125565987985462, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3787347305122877, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9084559382291537, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7586701202406159, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0141361058992437, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1955752082501494, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9256214741629201, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2330535376198541, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.898622526464523, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0750500262472285, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9807991804517053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.02683167669891, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.41757591261368154, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8554051543698025, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.9978553117946407, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8937561557701468, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.450774497553011, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0560076841721693, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.20956768308979556, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.499229945007117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4866443834344564, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0692163410834636, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0633451851427456, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7586701202406159, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4963336234633958, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.6346398893039646, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9697941570084335, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2330535376198541, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.978945393193091, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0750500262472285, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9807991804517053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.02683167669891, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.41757591261368154, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8554051543698025, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.388090054410245, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8937561557701468, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.4306426173548603, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0560076841721693, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.20956768308979556, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.499229945007117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4866443834344564, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6894382549143971, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0633451851427456, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7586701202406159, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4963336234633958, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1955752082501494, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3095970741800569, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2330535376198541, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.898622526464523, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3846451592415785, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9807991804517053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.038693886323626, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9967085409101909, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8554051543698025, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.8614379825570655, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.361052452789293, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.443214332305905, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.13770459704585059, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.20956768308979556, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.822127420139454, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07077909759933776, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4566929993578293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2285542578492583, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4916354308639996, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1520247024629395, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1955752082501494, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3095970741800569, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2242126481384312, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.10001973707684, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8196320525995038, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6239801830668851, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.125949809450243, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2600051501249585, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7555673338042503, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.413884282486065, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8937561557701468, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.450774497553011, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.31162434929430394, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.15769535416882097, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.5770565010303725, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3799085018292188, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3787347305122877, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9084559382291537, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7586701202406159, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4963336234633958, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1955752082501494, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3095970741800569, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2330535376198541, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.898622526464523, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7687703584042616, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9807991804517053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.2755423988614654, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.41757591261368154, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8554051543698025, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.9978553117946407, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.780036676791546, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.450774497553011, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6619146700166929, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4888393950926355, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.5770565010303725, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3799085018292188, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3787347305122877, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9084559382291537, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7586701202406159, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1520247024629395, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4011363700438286, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3095970741800569, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.951120223074211, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.898622526464523, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0750500262472285, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9807991804517053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.02683167669891, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.41757591261368154, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8554051543698025, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.9978553117946407, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.525091222952136, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.450774497553011, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0560076841721693, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.20956768308979556, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.499229945007117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4866443834344564, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0692163410834636, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0633451851427456, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7586701202406159, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4963336234633958, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1955752082501494, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3095970741800569, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2330535376198541, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.898622526464523, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0750500262472285, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9807991804517053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.02683167669891, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.41757591261368154, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8554051543698025, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.1981461101440445, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9537326612675652, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1981627709859946, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3921710919254062, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.34114290120815394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.203999694944724, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.042084286583298, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.255086783549853, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9735498903141573, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.145665174224718, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5295180870093281, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.8948160952028106, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.942152668014859, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1541230442336811, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.176188473339833, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5981054439083906, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7251280023779274, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.6767230463449274, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.8720743236827255, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2858496064006766, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6167920881235862, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9537326612675652, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.31977440618356245, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3921710919254062, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7711656163694118, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.203999694944724, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0294149054144761, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.255086783549853, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9735498903141573, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1698668922266928, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.25712072825016086, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.8948160952028106, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7290631701917041, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1541230442336811, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.247669149466181, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5981054439083906, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.897541415413318, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.2392275894391274, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.000183238974334, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8563712435261877, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1145805461610383, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2369947250905564, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1981627709859946, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8440086134798865, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6121035405316371, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.203999694944724, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6128300313219397, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.337715800578772, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9735498903141573, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.145665174224718, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5295180870093281, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.8948160952028106, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9816932448017259, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5932166612347951, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.176188473339833, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5981054439083906, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7251280023779274, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.6767230463449274, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.8720743236827255, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2858496064006766, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6167920881235862, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9537326612675652, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.31977440618356245, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7510363683611767, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7711656163694118, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.203999694944724, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0294149054144761, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1275269327120263, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9735498903141573, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1698668922266928, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.25712072825016086, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.8948160952028106, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5351265664352602, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1541230442336811, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.729076888950557, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6779141555923947, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.01419690242547289, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.9866960015171733, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6011470509553283, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9612307652654615, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5850781475776531, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9537326612675652, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3163500188031798, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.860178080112325, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2393382816815026, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.4431832223407466, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.02122884804081493, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.255086783549853, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.447668489148469, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5698434210725258, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.25712072825016086, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5655539580234972, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.942152668014859, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.30671276038696393, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.247669149466181, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4469137429378602, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.355277498202731, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.2392275894391274, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.000183238974334, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8699337095704218, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.048049552287014075, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.348374682888664, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5655923746019492, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.49478032865494437, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2939724614178366, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.203999694944724, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.042084286583298, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0278080610142095, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2959724863878055, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20739778288955146, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5848066156678893, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.9865597186020914, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5261757679084841, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.19220438813812646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.176188473339833, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8299613097058212, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7251280023779274, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7169866197041352, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.8720743236827255, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2858496064006766, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6936306890508168, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9537326612675652, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8212271374379154, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.0715992759091217, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2393382816815026, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.4431832223407466, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3032706783378557, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.255086783549853, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.23212620913291548, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9207962728892665, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5848066156678893, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.841349697247153, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6451135539889914, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.19220438813812646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.176188473339833, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5874355217274032, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7251280023779274, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.883296036391686, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.8720743236827255, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.39630361034272005, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.048049552287014075, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9537326612675652, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1981627709859946, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3921710919254062, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.34114290120815394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3718737440905553, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.042084286583298, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.255086783549853, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2959724863878055, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9207962728892665, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5848066156678893, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.8948160952028106, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.942152668014859, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1541230442336811, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.176188473339833, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7167630937529939, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.031398786929312, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.883296036391686, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.8720743236827255, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1705955539436893, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8081722311717283, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9537326612675652, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2599671193198185, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.543267352305613, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7618422936245205, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.203999694944724, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20057593262420437, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.255086783549853, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9735498903141573, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.145665174224718, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5295180870093281, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.8948160952028106, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3071643616857225, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.15354877995802677, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.729076888950557, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5981054439083906, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.897541415413318, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.6767230463449274, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.8720743236827255, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.46045600074414883, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3747619467274128, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9537326612675652, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.6591868191916697, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.720933962102838, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7711656163694118, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.203999694944724, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1879816276285329, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.5722618974017344, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9735498903141573, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1698668922266928, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5295180870093281, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.8948160952028106, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0492432295852503, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3096581835709698, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.176188473339833, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5981054439083906, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7251280023779274, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.9866960015171733, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.8720743236827255, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.46045600074414883, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6167920881235862, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5888828197678366, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.31977440618356245, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.860178080112325, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.05072029146610896, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8949625247252542, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1502466716538362, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.255086783549853, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.480944092782149, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.14843076987969617, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.25712072825016086, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.8948160952028106, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.942152668014859, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05623691175985185, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.247669149466181, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5981054439083906, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.609598623273695, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.2392275894391274, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.000183238974334, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7590081758678229, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1145805461610383, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9537326612675652, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.31977440618356245, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2765830412709418, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.34114290120815394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.203999694944724, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.042084286583298, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.099506131991116, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9735498903141573, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7968741777362058, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5295180870093281, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.8129142663573097, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.942152668014859, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5776286575893248, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.343142548068289, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5981054439083906, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.355277498202731, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.6767230463449274, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.000183238974334, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7590081758678229, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6167920881235862, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9537326612675652, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.31977440618356245, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.860178080112325, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.34114290120815394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.8610499218472487, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2773275805597297, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.255086783549853, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9735498903141573, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.14843076987969617, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.030745840224025767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.8948160952028106, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.839875391168976, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.06868985463641289, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.33694310871694, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5981054439083906, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.313387846057547, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.9866960015171733, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.000183238974334, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8423087048311926, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2064233589217997, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9537326612675652, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1981627709859946, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3921710919254062, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2674264351111468, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.347061352815091, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8822016081149032, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.255086783549853, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9735498903141573, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.145665174224718, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5295180870093281, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.8948160952028106, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.942152668014859, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1541230442336811, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.476751687159371, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5981054439083906, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7251280023779274, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.6767230463449274, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.3376715321265626, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2858496064006766, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6167920881235862, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9537326612675652, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1981627709859946, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3921710919254062, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.34114290120815394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.203999694944724, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.042084286583298, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.255086783549853, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1390528309411967, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7477482867327873, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5295180870093281, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.8948160952028106, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.942152668014859, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1541230442336811, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.176188473339833, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5981054439083906, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.1049292784975924, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.661390112564727, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.8720743236827255, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.004353368711817296, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6167920881235862, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9537326612675652, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.31977440618356245, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.517188148236883, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.34114290120815394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.8597583344539834, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0294149054144761, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.255086783549853, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9735498903141573, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1698668922266928, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2864361287222978, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.4284260170402487, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.942152668014859, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1541230442336811, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.247669149466181, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8522959163674261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.897541415413318, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.2392275894391274, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.000183238974334, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.46045600074414883, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9810493208411692, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9537326612675652, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.746672005562654, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3921710919254062, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7711656163694118, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.545381592068908, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0294149054144761, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.255086783549853, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9735498903141573, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2360846501847573, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.04373689793995028, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.8948160952028106, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3868260555395198, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1541230442336811, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.729076888950557, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5981054439083906, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.897541415413318, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.9866960015171733, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0473001089405596, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.46045600074414883, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3747619467274128, enabled: true}
species:
  - id: 65
    best_fitness: 10
    last_improved: 77
    created: 50
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041]
    representative:
      id: 9906
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.0503303016567578, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.9950212937329104, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.1277710203403812, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.3818534245679551, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -3.944117499585614, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.1522045386551645, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.6112564896325794, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.054094538468247244, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.3794379070855967, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.5973594177827176, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.5700911943091467, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.5824029816208788, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.0764866733938736, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -3.1847534956157886, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.5689829333895893, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.2806055713967615, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -3.171534239014579, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 3.6911138693706516, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.223228664447543, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.4176182300632494, enabled: true}
  - id: 139
    best_fitness: 9.508391496357474
    last_improved: 99
    created: 88
    members: [10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066]
    representative:
      id: 9961
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.6491621493034843, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.8741940425437933, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.3606063189412598, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.3044881791686596, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.373677058066975, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.7496566644105298, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.9025588771855881, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.3134466025702172, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.4698810932961903, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.196172345668647, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.7641451623616091, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.2131475012745327, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 2.358853602253136, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -3.7771715165437882, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.613814221690053, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.9719786279133111, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.5581097154505472, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 3.942637710904437, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.8453628806956677, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -3.1718210079703666, enabled: true}
  - id: 156
    best_fitness: 8.393730541818497
    last_improved: 97
    created: 92
    members: [10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082]
    representative:
      id: 9974
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.8596289404540394, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.443214332305905, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.4863352140653623, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.20956768308979556, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -3.520895105735027, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.9944845716902431, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.4566929993578293, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.9177152614110233, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.7586701202406159, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.6350308659893342, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -3.3643598808261417, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.3095970741800569, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.3579525918649442, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -5.2287423561544175, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.7426539538765706, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.9295183222353772, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.507339157204429, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.41757591261368154, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.36566780989771236, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -3.8412220484299984, enabled: true}
  - id: 166
    best_fitness: 6.8668206736936055
    last_improved: 99
    created: 97
    members: [10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9991
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.9537326612675652, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.5655923746019492, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 3.0715992759091217, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.34114290120815394, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -3.203999694944724, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.2773275805597297, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 2.255086783549853, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.2959724863878055, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.4811651129155315, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.5848066156678893, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.9233142760396305, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.5261757679084841, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.19220438813812646, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -4.729076888950557, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.5981054439083906, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.7251280023779274, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.883296036391686, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.8647141466766195, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.5733085380880918, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.12015858839751942, enabled: true}
  - id: 169
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10093]
    representative:
      id: 10093
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.5888828197678366, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.31977440618356245, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.860178080112325, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.05072029146610896, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.8949625247252542, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.1502466716538362, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 2.255086783549853, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.480944092782149, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.14843076987969617, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.25712072825016086, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -2.8948160952028106, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.942152668014859, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.05623691175985185, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -4.247669149466181, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.5981054439083906, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 3.609598623273695, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.2392275894391274, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.000183238974334, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.7590081758678229, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.1145805461610383, enabled: true}
champion:
  fitness: 10
  generation: 27
  genome:
    id: 2784
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.20498806184537433, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2028657694955221, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9742097215820164, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5420688940071895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7001385049091096, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.954251898579069, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9990428994058116, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2782208883071215, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.44448446994185853, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7252935007919051, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.39579386515689785, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.46020125099909276, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.23046653812832746, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8496398389003443, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.401186851498029, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.8792252467419237, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5888349339945007, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7244103220656832, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1312807096154032, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1038028160942686, enabled: true}
history:
  - [0, 2.8910152262457127, 0.047841719058197354, 0.33856638094353664, 0, 52, 4, 6, 20, 0]
  - [1, 2.8910152262457127, 0.06561115477225336, 0.37942554333537815, 0, 109, 5, 6, 20, 0]
  - [2, 2.8910152262457127, 0.045549191998531746, 0.3010012558620337, 0, 200, 4, 6, 20, 0]
  - [3, 3.2428182941161943, 0.06999208254687361, 0.43375542191560656, 0, 312, 6, 6, 20, 0]
  - [4, 3.2428182941161943, 0.04438663254474948, 0.33422841450145924, 0, 400, 2, 6, 20, 0]
  - [5, 3.2428182941161943, 0.034543971019939654, 0.32300595621239686, 0, 500, 3, 6, 20, 0]
  - [6, 3.2428182941161943, 0.042059942253781096, 0.33401686910978023, 0, 600, 3, 6, 20, 0]
  - [7, 3.2428182941161943, 0.03777805985584834, 0.32392580754172823, 0, 700, 5, 6, 20, 0]
  - [8, 3.2428182941161943, 0.034463777126372476, 0.32257475650716744, 0, 800, 5, 6, 20, 0]
  - [9, 3.2428182941161943, 0.03482147001880908, 0.32249116516961335, 0, 900, 4, 6, 20, 0]
  - [10, 4.367713927769598, 0.07732854687994982, 0.5385041117432297, 0, 1039, 4, 6, 20, 0]
  - [11, 8.601430675686055, 0.1520263058245694, 0.9745933086444878, 0, 1150, 3, 6, 20, 0]
  - [12, 8.601430675686055, 0.24387181174872347, 1.3393066494931998, 0, 1200, 4, 6, 20, 0]
  - [13, 8.601430675686055, 0.10522683508046582, 0.8602581458981208, 0, 1300, 7, 6, 20, 0]
  - [14, 8.483033559696128, 0.6313656835503416, 1.7709942785015407, 0, 1472, 2, 6, 20, 0]
  - [15, 8.483033559696128, 0.8606083221286854, 1.9909463392598743, 0, 1500, 1, 6, 20.01, 0.01]
  - [16, 8.483033559696128, 0.49561042742979255, 1.5839804561629027, 0, 1600, 1, 6, 20, 0]
  - [17, 8.483033559696128, 0.2887158892824673, 1.140761650674518, 0, 1700, 3, 6, 20, 0]
  - [18, 8.483033559696128, 0.12095016916524765, 0.8646756519554711, 0, 1800, 3, 6, 20, 0]
  - [19, 8.483033559696128, 0.23354932817242474, 0.9477142299130485, 0, 1900, 4, 6, 20, 0]
  - [20, 8.483033559696128, 0.3639614831405693, 1.3617251226643, 0, 2000, 1, 6, 20, 0]
  - [21, 8.483033559696128, 0.2777859875212894, 1.0647598891278274, 0, 2100, 2, 6, 20, 0]
  - [22, 8.483033559696128, 0.23594415079899353, 1.1669149958271803, 0, 2200, 3, 6, 20, 0]
  - [23, 8.483033559696128, 0.5308267948212897, 1.6798734446787282, 0, 2306, 2, 6, 20, 0]
  - [24, 8.483033559696128, 0.32663071381918996, 1.4370257151703263, 0, 2400, 3, 6, 20, 0]
  - [25, 8.483033559696128, 0.2985313872509622, 1.090202699158179, 0, 2500, 2, 6, 20, 0]
  - [26, 8.483033559696128, 0.2392884707561323, 0.9775824630539987, 0, 2600, 4, 6, 20, 0]
  - [27, 10, 0.45567462169233147, 1.7630543110054593, 0, 2784, 2, 6, 20, 0]
  - [28, 10, 0.35106697885012045, 1.6497443630789177, 0, 2800, 3, 6, 20, 0]
  - [29, 10, 0.10685116890748562, 0.9966164362852674, 0, 2900, 4, 6, 20, 0]
  - [30, 10, 0.18374539331675901, 1.1123534063153577, 0, 3000, 8, 6, 20, 0]
  - [31, 10, 0.13621324767963475, 1.0017581554801744, 0, 3100, 6, 6, 20.01, 0.01]
  - [32, 10, 0.21164363591488106, 1.2405447052408545, 0, 3200, 3, 6, 20, 0]
  - [33, 10, 0.22520803908034534, 1.2564067849729097, 0, 3300, 6, 6, 20, 0]
  - [34, 10, 0.22666924205272873, 1.2004047052582976, 0, 3400, 6, 6, 20, 0]
  - [35, 10, 0.26431577409747625, 1.2156584875007672, 0, 3500, 7, 6, 20, 0]
  - [36, 10, 0.4648527107314472, 1.8190997835767468, 0, 3600, 6, 6, 20, 0]
  - [37, 10, 0.4151711315937896, 1.4867606915605833, 0, 3700, 7, 6, 20, 0]
  - [38, 10, 0.6578749153763239, 2.1488011643584337, 0, 3800, 4, 6, 20, 0]
  - [39, 10, 0.49433856862291203, 2.0121512643312123, 0, 3900, 3, 6, 20, 0]
  - [40, 10, 0.3366748330887064, 1.5254317570189675, 0, 4000, 2, 6, 20, 0]
  - [41, 10, 0.22405627096614616, 1.3588495231272466, 0, 4100, 2, 6, 20, 0]
  - [42, 10, 0.3660047495330423, 1.647701511845583, 0, 4216, 4, 6, 20, 0]
  - [43, 10, 0.2360727250635179, 1.3937437842959026, 0, 4300, 5, 6, 20, 0]
  - [44, 10, 0.26373781873991925, 1.3396864047417416, 0, 4400, 3, 6, 20, 0]
  - [45, 10, 0.3049232655454329, 1.12778231257757, 0, 4500, 3, 6, 20, 0]
  - [46, 10, 0.44204346823155466, 1.4046778882822297, 0, 4600, 2, 6, 20.01, 0.01]
  - [47, 10, 0.5365752142763351, 1.6352486213186908, 0, 4700, 3, 6, 20, 0]
  - [48, 10, 0.28963654875079536, 1.494966535622021, 0, 4800, 2, 6, 20, 0]
  - [49, 10, 0.5659561816929293, 1.7840605806863197, 0, 4900, 4, 6, 20, 0]
  - [50, 10, 0.550242917960279, 1.7972401150671165, 0, 5000, 5, 6, 20, 0]
  - [51, 10, 0.47700472648476394, 1.5540347412214663, 0, 5100, 6, 6, 20, 0]
  - [52, 10, 0.3664665950057935, 1.167334898998643, 0, 5200, 6, 6, 20, 0]
  - [53, 10, 0.5058920680249676, 1.622831712957372, 0, 5300, 7, 6, 20, 0]
  - [54, 10, 0.5549686117859989, 1.2758209188307188, 0, 5400, 7, 6, 20, 0]
  - [55, 10, 0.5785389631644711, 1.5755386968156018, 0, 5500, 5, 6, 20, 0]
  - [56, 10, 0.4008908877601919, 1.243967601320305, 0, 5600, 8, 6, 20, 0]
  - [57, 10, 0.707032099121297, 1.7845535692865415, 0, 5700, 11, 6, 20, 0]
  - [58, 10, 0.5873623657231485, 1.600378641709187, 0, 5800, 7, 6, 20.01, 0.01]
  - [59, 10, 0.620983626774948, 1.6935360324903799, 0, 5900, 5, 6, 20, 0]
  - [60, 10, 0.9796241827535696, 2.273490336215824, 0, 6000, 8, 6, 20, 0]
  - [61, 10, 0.5555746318334932, 1.6307152699861578, 0, 6186, 6, 6, 20, 0]
  - [62, 10, 0.7742157798215551, 1.968871852313953, 0, 6237, 4, 6, 20, 0]
  - [63, 10, 0.568746446869918, 1.6076911942868433, 0, 6344, 2, 6, 20, 0]
  - [64, 10, 0.5571570581740518, 1.46741496762267, 0, 6441, 2, 6, 20, 0]
  - [65, 10, 0.5614146822484103, 1.5754701859363454, 0, 6565, 3, 6, 20, 0]
  - [66, 10, 0.583069953702389, 1.6990825649026478, 0, 6649, 4, 6, 20, 0]
  - [67, 10, 0.7898155498090191, 2.011876486735007, 0, 6724, 8, 6, 20, 0]
  - [68, 10, 0.6773696515036808, 1.9522419338869512, 0, 6837, 5, 6, 20, 0]
  - [69, 10, 0.5555401483927889, 1.668959068870202, 0, 6922, 5, 6, 20, 0]
  - [70, 10, 0.7263625624296618, 1.843247156837692, 0, 7016, 5, 6, 20, 0]
  - [71, 10, 0.39650475505438343, 1.5565848934983881, 0, 7155, 5, 6, 20, 0]
  - [72, 10, 0.4674764302466881, 1.4530255125603404, 0, 7223, 4, 6, 20, 0]
  - [73, 10, 0.42508000429662873, 1.6049370500922326, 0, 7323, 6, 6, 20, 0]
  - [74, 10, 0.40630473611731316, 1.4782483972465075, 0, 7454, 7, 6, 20, 0]
  - [75, 10, 0.44464607271702955, 1.5167595674415024, 0, 7556, 8, 6, 20, 0]
  - [76, 10, 0.5996338415062149, 1.8928276092885308, 0, 7641, 9, 6, 20, 0]
  - [77, 10, 0.6105716672294325, 1.9785189664111267, 0, 7746, 4, 6, 20.01, 0.01]
  - [78, 10, 0.5650193294325488, 1.6761366421939288, 0, 7800, 8, 6, 20, 0]
  - [79, 10, 0.7146143618746669, 1.7384851406528763, 0, 7900, 7, 6, 20, 0]
  - [80, 10, 0.46461837775844295, 1.4920307039704612, 0, 8000, 9, 6, 20, 0]
  - [81, 10, 0.5877218729102814, 1.769481923877065, 0, 8100, 8, 6, 20, 0]
  - [82, 10, 0.6960963972599131, 1.9272302298234665, 0, 8227, 9, 6, 20, 0]
  - [83, 10, 0.6535472076174571, 1.9006313389875016, 0, 8308, 11, 6, 20, 0]
  - [84, 10, 0.9625387277614107, 2.038119014195825, 0, 8423, 9, 6, 20, 0]
  - [85, 10, 0.5813714459636073, 1.611808201235991, 0, 8500, 8, 6, 20, 0]
  - [86, 10, 0.7617265008912615, 1.8023117970703344, 0, 8600, 8, 6, 20, 0]
  - [87, 10, 0.9889367295821384, 2.0669747074933866, 0, 8700, 6, 6, 20, 0]
  - [88, 10, 0.9224995745979443, 1.9593056616685012, 0, 8800, 10, 6, 20, 0]
  - [89, 10, 0.9903586238503678, 2.2639682351251853, 0, 8900, 9, 6, 20.01, 0.01]
  - [90, 10, 0.6974539583219438, 1.7603440588161128, 0, 9000, 11, 6, 20.01, 0.01]
  - [91, 10, 0.8660758475916007, 1.9291994277380842, 0, 9100, 16, 6, 20, 0]
  - [92, 10, 1.1620017191772718, 2.2937901923871036, 0, 9200, 14, 6, 20, 0]
  - [93, 10, 0.9457930106841307, 2.3730562750972584, 0, 9300, 11, 6, 20, 0]
  - [94, 10, 1.042095725884314, 2.1943033491881154, 0, 9400, 11, 6, 20, 0]
  - [95, 10, 1.3001590617878938, 2.5094362289496335, 0, 9500, 8, 6, 20, 0]
  - [96, 10, 1.457709047875307, 2.83977282091598, 0, 9600, 8, 6, 20, 0]
  - [97, 10, 1.431049910924847, 2.7482217323522904, 0, 9700, 8, 6, 20, 0]
  - [98, 9.891440634812973, 1.0076145946185435, 2.2695977658531534, 0, 9800, 6, 6, 20, 0]
  - [99, 10, 1.6509006728352715, 2.9352892030647895, 0, 9927, 7, 6, 20, 0]
# checksum fnv1a64 081ccce9d6430274
