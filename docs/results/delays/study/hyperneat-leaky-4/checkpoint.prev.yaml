taugait_checkpoint: 1
generation: 63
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

rng: 5501368916946664455 6867574859784073215 1556583244249707135 4884553189925117292 11715341480065733108 706049572469108158 16469608005668624871 15274023604154599241 16090441821910257791 11506782521571863485 11208105444482763804 16230169469336594378 8081811494271924952 10632112489711882235 15133386788212561782 1258205889339173784 10731964857927729056 3136480891637068388 12344834708506705613 12315438499722448252 16839551621357051376 15333642547722300952 5352689317543153608 10424971190542938672 13517163778161724057 1163928546508496202 17002515058519322955 8537917587526568311 15861791813016031128 7072229238973187221 8551123931525744650 10217349821524168861 16169856406705789698 54782350406649963 9621402151098404791 3545387621100664948 5812682199624186204 8181602463783833183 969044341236984514 5421227107988225394 11158728425371095545 18411804309552053189 2699457358553130817 8257370380311661185 6609952095951922803 3731979535315305272 4093194014135014053 7266720523289385009 10616865247863865589 2030307396723058623 13392585840456856551 12311667344201360772 14776883392813214494 15472554213642778897 18276637586892803172 1616006320185550606 14579981542123152305 15448965909644669380 13109100431924091331 8914111191491947300 6291763853061252605 5381468337439014461 18215655826468879272 3809412100718554389 5844728482317920545 1407621891121769494 14937186828627617023 7567484564825616861 12128130251313801591 8000994468455685971 13865605659203740637 4102366168242005788 10614218004510101097 2043109069608477100 5096436871548781725 18230242024073379837 16292539772815314668 7428859580648593351 12591740230716230672 10250927746359733368 16947808376654339262 2618563510417628053 14237718233137952243 15590949261319994003 13194260392165809459 12317490256362929642 16422374760225529937 14044483043610832576 11790979136827496701 1259151457953132290 17358183453202386811 11590850315181376595 10414433274194899984 15496087575687289803 911372707388908050 6038039020749203537 10063800952668013272 2625530162203523030 5781348088389981685 15504310879575646796 4168278129386476508 10049142899576933678 15205202380347714049 7455879813066816068 5293355707823419267 9556162619461714652 625703317103565197 5209163735433253181 18017408350670757948 1173401658186947849 16279608795912995551 5877170188540014294 17807602211477033843 16680397669251668679 785300302461604370 2272316840986769012 13293596921345297524 1366500063369296299 8412127345504322126 10561511096220817233 894016374935934133 5375385916363576925 12617523460063647895 13960613113445338323 12356898712093631245 18303595108174580332 9769084852834455671 15382149587163556852 17736632470207840360 15544943854630346393 594510661244073336 3319250803433007140 12006883723513149142 15567590977494594107 11217630136070662100 2680292474357690168 9219172549425293049 813095497113186329 17316960107297719190 1757985600001103954 4465717855416856064 4808752500029531113 3355031847797406233 748023674141117413 3400220896183281517 5616029248214595962 1169044481886739255 15358419070235213223 14301565219458934873 12077234719109017431 14452290702554548920 3273738730173382454 14076834954127588409 1009059653798995246 12234674505381106971 16698446901523309139 9757284918298949532 17520859526585035013 5787787299717724272 6540260243485475200 813551927673482757 2233996550743484509 14310143827478461375 4909760859244912244 7625267950213839675 3910959030107686004 569337347036833454 1453479199583052137 4632679483561706212 9249950161448201658 12058332836659243258 16215883840272827272 4677641490890771516 15825261219531695668 5749339969029837957 10082160554664442279 11654900680132767505 17913898520629814012 2897757224705798823 1739900577348954996 12653169220761187163 7587829323569105525 4317259473619660158 5871259498594557006 2429638340782277254 11327239044959967680 8968032705933566652 901762495955909551 15339633252876872226 3894090599139037077 4501689447889953624 1453779415573258023 15562791980874576124 12713372438242014755 2271894117438767231 9496121805705653316 17416764036583370793 9998307186303640324 5651075786753610241 7177704605316505427 11296670695429650182 8082847564988839672 17588296521857151801 5326735381143208600 1916566511822654812 12730142637963286062 6692184831509641709 4173312180547076216 8094679257458688928 8221204194745929937 16955543915394891817 5474966236874624410 17962641977753664793 4796531182269283308 11115682194316781423 8491123362460258683 6976157927237966928 2846563655070874603 512721743603138144 467823829541101018 221064153891969980 1834353339556787756 14892815341395098730 36591243541843811 8837182279633565876 6428325030023240237 18301897983548438359 14591779391055102422 14667272909963082887 15485367157071587667 10431214677607331181 5983054865428780028 16455238909567400531 7595363300727814035 11118797876296134598 4285220799486724812 6248144359915231103 11260945738431609800 17481139239290201571 1358461487808949946 5312123697634842812 6007617672217987735 13710670076795959634 10227995686057335555 9825880790456293422 758582880097038486 15616289964906804376 6867422486712980949 17669890592415331603 17630357436052834406 17813498255520412466 7312617510154846344 1893412631448680692 4868238768126787785 7379075813248007843 1879987301581504009 8244328321073694818 12727550349889927489 16587110662193312884 5137243344804607965 5297025749261312025 7439248582958188398 879860181693692859 16352928280417072875 18102514178170669202 14342061448181882800 15595168456326982346 3608541164936950478 9720320777091120246 17495611826809799581 3304667310362170319 16582743615468014130 6311300448445111452 12900039782928326372 9920552864836910129 7896967720247166719 10295331817475551333 6119231654294082661 11425669232668615132 4257203486336367250 9889903771769750931 10478943185430590198 394465651868328484 10542566673520563640 9892017244790953553 16973227845313528389 18012307367601170679 418899774110959906 8837800444190173416 7120430254284438835 17268240679783857036 393636502353964809 4388423962656186641 12646535690804574086 228000879880207820 2236153637333677613 335326709965245965 18011936771923437975 6127847211929167521 5452612649006705520 15383161862323714946 18294888659275680752 11029794028875276042 762578116422112771 6630047563214423492 10893107116081768873 12756864846645808066 12526448243098434494 1767983468094631761 15390167898580430953 17349381136464306930 253389346015503801 124
next_genome_id: 6400
next_species_id: 16
threshold: 6
innovations:
  next_node: 12
  next_innovation: 20
  connections: [[0, 5, 0], [0, 6, 5], [0, 8, 12], [0, 9, 14], [1, 5, 1], [1, 6, 6], [1, 10, 16], [2, 5, 2], [2, 6, 7], [2, 7, 10], [3, 5, 3], [3, 6, 8], [4, 5, 4], [4, 6, 9], [4, 11, 18], [7, 6, 11], [8, 6, 13], [9, 5, 15], [10, 5, 17], [11, 5, 19]]
  splits: [[0, 5, 9], [0, 6, 8], [1, 5, 10], [2, 6, 7], [4, 5, 11]]
genomes:
  - id: 6300
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3490099124298656, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9221762924418319, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0447550570546034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6703455032741372, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3738299998986623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7763338275242297, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8892802243246674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3597636203746208, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5585842353585224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 6301
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.203978451241655, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.054479431825718, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.459379048258437, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4945528000729662, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.287316585533201, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4805186546563203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4750409359915079, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4099401110564265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9621584734691788, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8172742899376895, enabled: true}
  - id: 6302
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9992972292051174, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.070126222845091, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8734768861682902, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6324904108428469, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.76911280282617, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.1609023263843414, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8892802243246674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2058508053920398, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6303875500644243, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3654367197177397, enabled: true}
  - id: 6303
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
      - {innovation: 0, source: 0, target: 5, weight: -3.388598323390386, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.41606492897534353, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5100303332009926, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.288542076501908, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.369916697710451, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6565473870562846, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2851814387166191, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6150512126564243, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.14727141511712416, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3654367197177397, enabled: true}
  - id: 6304
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.818818987542361, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8581661243393641, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.17074453559331493, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.2990085077022453, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.241253369091735, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.291549580131981, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10687196007823074, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6728315800472663, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19293071336187695, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.215037921985779, enabled: true}
  - id: 6305
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5996750681226382, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9413662011655186, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8734768861682902, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6324904108428469, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.528109826385911, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7763338275242297, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6268542705146819, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2058508053920398, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.42201525007205315, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9407910854394823, enabled: true}
  - id: 6306
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.252630734752244, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.631716813464129, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7868906118082384, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8039405100756212, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.864368758800371, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.6337948436510206, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9191237975064788, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7666776965000413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8189828288185597, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8119782070151317, enabled: true}
  - id: 6307
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.2166760087493165, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.400295374587788, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7868906118082384, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.105038814641683, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.4704721336933995, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.291549580131981, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4194470698380828, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.045934708874337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8189828288185597, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8172742899376895, enabled: true}
  - id: 6308
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2676250425562925, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8581661243393641, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.025047145766990978, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3458629581167396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6538883228876897, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.0494362062085276, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04520200172132732, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6023881339952448, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8862995628123884, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.678074782952092, enabled: true}
  - id: 6309
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.632001796276322, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0428291655697, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1393097347459869, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6246089688655914, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.424639951671557, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4805186546563203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.01548807441018829, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9985488504864348, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.243226957794838, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8172742899376895, enabled: true}
  - id: 6310
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.322321690900992, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.1079607285516824, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7263312669572612, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9879927995635147, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.287316585533201, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.970754250279879, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2851814387166191, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.364037961004981, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7152577259033865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3566504579242956, enabled: true}
  - id: 6311
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.203978451241655, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5608417715402036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5899779147880264, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7361062159227121, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.631341638680122, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4805186546563203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8818213735646081, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.29285716623966, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8252537434144056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8172742899376895, enabled: true}
  - id: 6312
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.105697487285375, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9413662011655186, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.405343916180701, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7680064298890863, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.287316585533201, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4805186546563203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.004607691449796579, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3679523300349983, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4197994293379086, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.13100400810729973, enabled: true}
  - id: 6313
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.075453189963724, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8581661243393641, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2366344805695506, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1565896873929573, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.084952140375376, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.0494362062085276, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8920818870877045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5747072211336766, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.908269184905837, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5321729648057489, enabled: true}
  - id: 6314
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.203978451241655, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8700023286080723, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.261450121999, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7361062159227121, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.578177264966214, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.340471911488494, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.01548807441018829, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.1838035676678245, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8922820478190527, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8172742899376895, enabled: true}
  - id: 6315
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7526753865755245, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6225649374089912, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.025047145766990978, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7361062159227121, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7650666056012847, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4805186546563203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8818213735646081, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6728315800472663, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.6448397065443685, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6300421648157741, enabled: true}
  - id: 6316
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -5.348283217675522, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8700023286080723, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5100303332009926, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7361062159227121, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.7235429446635884, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.340471911488494, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6268542705146819, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.073221997840451, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.42201525007205315, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8172742899376895, enabled: true}
  - id: 6317
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5996750681226382, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.070126222845091, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8734768861682902, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8381519546027714, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.76911280282617, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.626451833098238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8892802243246674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3575566401892454, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06531714724152904, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9407910854394823, enabled: true}
  - id: 6318
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.313474115541673, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.532330628011489, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7068280441949479, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5326330501919909, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.864368758800371, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.6337948436510206, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5705296659853174, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3292667345270432, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4868123589960703, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8172742899376895, enabled: true}
  - id: 6319
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.203978451241655, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.20557161260769907, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.4912555572748234, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6246089688655914, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.574759483326996, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.866537525135094, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8818213735646081, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.9545120535412943, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.09007596362227921, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8172742899376895, enabled: true}
  - id: 6320
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.203978451241655, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2398865157047516, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1301074842249899, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2046846613033544, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.094413612869239, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.078198597859942, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.10753419351116728, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1977064462696996, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6303875500644243, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3654367197177397, enabled: true}
  - id: 6321
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2981534788597513, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8700023286080723, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.605760086761141, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4090200505538122, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.3387034107056315, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.250801090065618, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.06971756800216247, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.582938137347215, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.027921991088127582, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8172742899376895, enabled: true}
  - id: 6322
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7117764868046987, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5449038747097767, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1393097347459869, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0239276765291714, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.372105028637173, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.240774906468851, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8892802243246674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.045934708874337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5585842353585224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8209796934457552, enabled: true}
  - id: 6323
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6985098465632791, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.24252051646813966, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0447550570546034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6703455032741372, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3738299998986623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4605413215274146, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6576781592607112, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4751021635638715, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7143646767465042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 6324
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.105697487285375, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.85058245925548, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9796976415186107, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1737808053340908, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.476703750033819, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.340471911488494, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.01548807441018829, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.279535681731913, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8252537434144056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8172742899376895, enabled: true}
  - id: 6325
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.756401202496201, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.35962651467347706, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8252407408453313, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1565896873929573, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.69509197079215, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4805186546563203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6228569873859414, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8265855026946033, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.553173785695984, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.009954324212450127, enabled: true}
  - id: 6326
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.464266099523782, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.35962651467347706, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0447550570546034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1565896873929573, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3738299998986623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.9678359197350437, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.020272412823350905, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8265855026946033, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.908269184905837, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5321729648057489, enabled: true}
  - id: 6327
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.203978451241655, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.516518547041353, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4826216663236151, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7361062159227121, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.092452591589038, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4805186546563203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.004607691449796579, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.1705673121358595, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19293071336187695, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.13100400810729973, enabled: true}
  - id: 6328
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.203978451241655, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9561214539384116, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1547064419961117, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7361062159227121, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.703371923037446, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.340471911488494, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.01548807441018829, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7958162176375154, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.764381679418674, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.44208792603872754, enabled: true}
  - id: 6329
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.243300124214091, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.20557161260769907, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2375064097798298, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7776776790902082, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.241253369091735, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.291549580131981, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4194470698380828, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.045934708874337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3005642295331329, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7613430541217469, enabled: true}
  - id: 6330
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.203978451241655, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2398865157047516, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5100303332009926, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2046846613033544, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.241253369091735, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.291549580131981, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2851814387166191, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0942284937444473, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6303875500644243, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.215037921985779, enabled: true}
  - id: 6331
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.203978451241655, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1802043548466825, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7263312669572612, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.4387627952470248, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.287316585533201, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.7296027179089695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.577204042092205, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4099401110564265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9771332261343211, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8172742899376895, enabled: true}
  - id: 6332
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8613446375615306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.054479431825718, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.05169637088754314, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1064830791844793, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.372105028637173, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.970754250279879, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.21382885870655446, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6545206605976723, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8268865875981585, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5271900787488739, enabled: true}
  - id: 6333
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.203978451241655, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.85058245925548, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9884614882793897, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13342304641030212, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.726167360774014, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.340471911488494, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0034500783769313426, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2684539727661996, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1892210464678064, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5321729648057489, enabled: true}
  - id: 6334
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5995121353289496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8581661243393641, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1094425912386483, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3458629581167396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.864368758800371, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.143107776877081, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10687196007823074, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6728315800472663, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8189828288185597, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8172742899376895, enabled: true}
  - id: 6335
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6843800952751578, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0662876081560646, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5899779147880264, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4600128788982325, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.110729503043685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.0494362062085276, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.22859612792573736, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4099401110564265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3332603369889127, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5779452535829092, enabled: true}
  - id: 6336
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.569142059074351, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8581661243393641, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1981443439396361, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3458629581167396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.110729503043685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.143107776877081, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10687196007823074, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6728315800472663, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.9406301846054, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6300421648157741, enabled: true}
  - id: 6337
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.203978451241655, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9413662011655186, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.005689393164489, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.023332364741614, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.287316585533201, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4805186546563203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.21315674226759954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3575566401892454, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9109434559610285, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8172742899376895, enabled: true}
  - id: 6338
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0308526926002064, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8581661243393641, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.02030734886501806, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4085146121921603, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.110729503043685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.857172896718693, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10687196007823074, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6728315800472663, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8189828288185597, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.055220243233136, enabled: true}
  - id: 6339
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.105697487285375, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7532888936841875, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2515711453373204, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7975315069835172, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.287316585533201, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4805186546563203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6268542705146819, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3575566401892454, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.04349614697535348, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8172742899376895, enabled: true}
  - id: 6340
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.7376498367788935, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8700023286080723, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1547064419961117, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6246089688655914, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.476337690981547, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.340471911488494, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3460720421784069, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7958162176375154, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8525020983056737, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5771095648828799, enabled: true}
  - id: 6341
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2676250425562925, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8581661243393641, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.025047145766990978, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3458629581167396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.110729503043685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.0494362062085276, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10687196007823074, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6728315800472663, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.9406301846054, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2247775193839978, enabled: true}
  - id: 6342
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3490099124298656, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9221762924418319, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.025047145766990978, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6703455032741372, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3738299998986623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.0494362062085276, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7664914739760453, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3597636203746208, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.9406301846054, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8174219735851298, enabled: true}
  - id: 6343
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.313474115541673, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.532330628011489, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4826216663236151, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7776776790902082, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.241253369091735, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.6337948436510206, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5705296659853174, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.045934708874337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19293071336187695, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.215037921985779, enabled: true}
  - id: 6344
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5996750681226382, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9413662011655186, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5100303332009926, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8171659353656433, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.287316585533201, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4805186546563203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9734816187094898, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2058508053920398, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9665471873365223, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8172742899376895, enabled: true}
  - id: 6345
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.203978451241655, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8581661243393641, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0970316796561508, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3458629581167396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.69509197079215, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.0494362062085276, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10687196007823074, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6728315800472663, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.145067067676171, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8172742899376895, enabled: true}
  - id: 6346
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5996750681226382, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.542717540052341, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8734768861682902, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6324904108428469, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.76911280282617, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6819694910557716, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8892802243246674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2058508053920398, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9665471873365223, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9407910854394823, enabled: true}
  - id: 6347
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5743993773786285, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8581661243393641, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5100303332009926, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1493799209542044, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.287316585533201, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.207234105016774, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10687196007823074, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6728315800472663, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.42201525007205315, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8172742899376895, enabled: true}
  - id: 6348
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.9112150987125545, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0662876081560646, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7444577094101956, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.30775525871243636, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.5442153028130665, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4805186546563203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8818213735646081, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4099401110564265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.033762691860219685, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.539495976054212, enabled: true}
  - id: 6349
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7527843878297749, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.140278553287405, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9796976415186107, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.41663410855608923, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.287316585533201, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.340471911488494, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5533187827543792, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.582655700135741, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8252537434144056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8116235541296378, enabled: true}
  - id: 6350
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.203978451241655, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8353193271944732, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7263312669572612, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5693187030469404, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.287316585533201, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.7296027179089695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.577204042092205, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4099401110564265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.42201525007205315, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6961178306711375, enabled: true}
  - id: 6351
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.818818987542361, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.953469389284298, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.16720004595416366, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.499628446578863, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.185263127790005, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.291549580131981, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4194470698380828, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.045934708874337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19293071336187695, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.215037921985779, enabled: true}
  - id: 6352
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.203978451241655, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2398865157047516, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5100303332009926, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.44232487814472793, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.5442153028130665, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4638551909158073, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.335502292491203, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.570280927863206, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.42601916883366214, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7228501938616694, enabled: true}
  - id: 6353
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.818818987542361, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.516518547041353, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6919907005214812, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7776776790902082, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.241253369091735, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.291549580131981, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4194470698380828, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8559758534521427, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19293071336187695, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.215037921985779, enabled: true}
  - id: 6354
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.105697487285375, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8843982618654738, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5100303332009926, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8171659353656433, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9454282977681623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4805186546563203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.048132392514686706, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3575566401892454, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.42201525007205315, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8172742899376895, enabled: true}
  - id: 6355
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5743993773786285, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.770310643981297, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1547064419961117, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7361062159227121, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.110729503043685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.143107776877081, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.31294517923491516, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6728315800472663, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.180017517291791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8424160654983444, enabled: true}
  - id: 6356
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.8565199372865915, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8581661243393641, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.605760086761141, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3458629581167396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.392010138155846, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.0494362062085276, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.06971756800216247, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.132052987636537, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.65499229122246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2497718453397693, enabled: true}
  - id: 6357
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5743993773786285, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8581661243393641, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4826216663236151, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.2990085077022453, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.4114596474813177, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.143107776877081, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4194470698380828, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2995263646379995, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19293071336187695, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.215037921985779, enabled: true}
  - id: 6358
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.9698967238923437, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7686686621130603, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7263312669572612, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.887465066740432, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.4761338635149777, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.7296027179089695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3330627833269597, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.662379490845622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0149883331478164, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8172742899376895, enabled: true}
  - id: 6359
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.8565199372865915, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6429985805618728, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.605760086761141, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8991851703859086, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.287316585533201, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4805186546563203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5987414003495942, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.364037961004981, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9987254760406659, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8172742899376895, enabled: true}
  - id: 6360
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5057689696976857, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.20557161260769907, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4255201401671061, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8171659353656433, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.535432700775935, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4805186546563203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10687196007823074, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6922785630777182, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3928812104238453, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8172742899376895, enabled: true}
  - id: 6361
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.313474115541673, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.866532605930013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8298237152170096, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6703455032741372, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.864368758800371, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.6337948436510206, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8892802243246674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3597636203746208, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5585715676452676, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9983992075972143, enabled: true}
  - id: 6362
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9157864921344052, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0850804013915918, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9231275516173132, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3458629581167396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.0558168765850104, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.143107776877081, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.01548807441018829, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.582655700135741, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8252537434144056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.517843306875295, enabled: true}
  - id: 6363
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.203978451241655, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.85058245925548, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9796976415186107, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5655632444038641, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.264797837712863, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.340471911488494, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.01548807441018829, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8616267093231922, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8252537434144056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.517843306875295, enabled: true}
  - id: 6364
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.203978451241655, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5608417715402036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4765707862954909, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7361062159227121, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.5442153028130665, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4805186546563203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8818213735646081, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4099401110564265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3332603369889127, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8172742899376895, enabled: true}
  - id: 6365
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.253066472931625, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.054479431825718, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.459379048258437, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.3535160152274885, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.0794778927456825, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.143107776877081, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.01548807441018829, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6728315800472663, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.670233817093243, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8172742899376895, enabled: true}
  - id: 6366
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.49311828896782, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.85058245925548, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9796976415186107, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4082258241216709, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.241253369091735, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.291549580131981, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.01910996133515615, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.582655700135741, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19293071336187695, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.05334660646489331, enabled: true}
  - id: 6367
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.347565705460409, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9413662011655186, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7868906118082384, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5801313378484232, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.287316585533201, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.6337948436510206, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9013847218102671, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3292667345270432, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.42201525007205315, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8172742899376895, enabled: true}
  - id: 6368
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.036029077070314885, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.070126222845091, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8734768861682902, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6324904108428469, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.76911280282617, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.291549580131981, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4194470698380828, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.045934708874337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9665471873365223, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.215037921985779, enabled: true}
  - id: 6369
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.203978451241655, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0662876081560646, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5899779147880264, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7361062159227121, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.5442153028130665, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.950160848217171, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8818213735646081, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4099401110564265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3332603369889127, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8172742899376895, enabled: true}
  - id: 6370
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.203978451241655, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8700023286080723, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1547064419961117, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7361062159227121, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.313452342473936, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.340471911488494, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.01548807441018829, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7958162176375154, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8922820478190527, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8172742899376895, enabled: true}
  - id: 6371
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.78838416959799, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9413662011655186, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4826216663236151, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7776776790902082, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.241253369091735, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4805186546563203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4194470698380828, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3575566401892454, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.42201525007205315, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5381233821758189, enabled: true}
  - id: 6372
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.203978451241655, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5947259201549016, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.025047145766990978, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.023332364741614, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.0927904912269137, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4805186546563203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10687196007823074, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.364037961004981, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6531090732168194, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8172742899376895, enabled: true}
  - id: 6373
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5996750681226382, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5608417715402036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.405343916180701, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7361062159227121, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.5442153028130665, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4805186546563203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.004607691449796579, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4099401110564265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8252537434144056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.13100400810729973, enabled: true}
  - id: 6374
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.803526755597604, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.85058245925548, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9796976415186107, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3223214735109756, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.726167360774014, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.340471911488494, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8892802243246674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.582655700135741, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7425977416566117, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.08897137429784696, enabled: true}
  - id: 6375
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.203978451241655, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9221762924418319, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5899779147880264, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7361062159227121, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.5442153028130665, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.8390082324417323, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8892802243246674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4099401110564265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3332603369889127, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8172742899376895, enabled: true}
  - id: 6376
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.203978451241655, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7686686621130603, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.708777761079957, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5693187030469404, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.7352513696021856, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.7296027179089695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4194470698380828, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.045934708874337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5819239590580958, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.215037921985779, enabled: true}
  - id: 6377
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.105697487285375, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.052729246207763, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5431297110737022, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3458629581167396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.139521205123937, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.968789600071407, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6268542705146819, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3575566401892454, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.771765494788682, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2884610649893222, enabled: true}
  - id: 6378
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.313474115541673, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.2294110546358668, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0007287779716223, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.851925330349704, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.864368758800371, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.340471911488494, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5705296659853174, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3093965573948907, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8922820478190527, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8172742899376895, enabled: true}
  - id: 6379
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.203978451241655, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7686686621130603, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0447550570546034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6703455032741372, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3738299998986623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7763338275242297, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.577204042092205, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1215211668171885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5585842353585224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9498899943693757, enabled: true}
  - id: 6380
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.8565199372865915, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8700023286080723, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.605760086761141, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7361062159227121, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.3387034107056315, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.805953161539135, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7107683422578, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.132052987636537, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0927978153584594, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8172742899376895, enabled: true}
  - id: 6381
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.940499662346132, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2398865157047516, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5100303332009926, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8883437553989192, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.5442153028130665, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.8036104380573748, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2851814387166191, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5756324651096527, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8252537434144056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.13100400810729973, enabled: true}
  - id: 6382
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.322321690900992, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0662876081560646, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7263312669572612, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8991851703859086, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.287316585533201, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.3358623737601003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8818213735646081, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4099401110564265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3332603369889127, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8172742899376895, enabled: true}
  - id: 6383
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.632001796276322, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.47880631620461145, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1393097347459869, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6246089688655914, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.372105028637173, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.240774906468851, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10687196007823074, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.045934708874337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.243226957794838, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5271900787488739, enabled: true}
  - id: 6384
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4996235341082369, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.054479431825718, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.08285685403946824, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8991851703859086, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.6290705986195055, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.291549580131981, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2464181527011875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.045934708874337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19293071336187695, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7777789624706826, enabled: true}
  - id: 6385
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9546974766868503, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8503024847060034, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0447550570546034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.14788832960622, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3738299998986623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7763338275242297, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8892802243246674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3597636203746208, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5585842353585224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 6386
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.75594449985152, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0662876081560646, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0356849684727285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.17282529718716777, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.025478470870398, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.340471911488494, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.01548807441018829, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4099401110564265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.206271354791919, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8172742899376895, enabled: true}
  - id: 6387
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6710501038221515, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2398865157047516, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5100303332009926, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6698366328047197, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.3862774172769345, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.337218550268536, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5996003375856782, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.364037961004981, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6303875500644243, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2630474772162121, enabled: true}
  - id: 6388
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5996750681226382, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.070126222845091, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4826216663236151, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6324904108428469, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.3025131206010165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.291549580131981, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8892802243246674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2058508053920398, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19293071336187695, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9492410614388633, enabled: true}
  - id: 6389
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.013301934631209, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.20557161260769907, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1393097347459869, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6246089688655914, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.509249788903199, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.240774906468851, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10687196007823074, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.045934708874337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.243226957794838, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5271900787488739, enabled: true}
  - id: 6390
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5996750681226382, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2292481163748188, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8734768861682902, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.678003482934411, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.49692450881219, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7763338275242297, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6960675099626485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2058508053920398, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9665471873365223, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7200901461062315, enabled: true}
  - id: 6391
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.035426960689249, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8581661243393641, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6401214979548387, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.023332364741614, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.69509197079215, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.25618066948326, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.01548807441018829, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1325133911795713, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.145067067676171, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8172742899376895, enabled: true}
  - id: 6392
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.8565199372865915, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8700023286080723, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8734768861682902, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7361062159227121, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.068443448993067, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4805186546563203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.06971756800216247, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2058508053920398, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9665471873365223, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9407910854394823, enabled: true}
  - id: 6393
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.203978451241655, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8581661243393641, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.025047145766990978, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.5817081251390657, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.5442153028130665, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4805186546563203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.004607691449796579, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1150107169401169, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.9406301846054, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6423456097962564, enabled: true}
  - id: 6394
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6275617757217002, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2753809547914798, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7263312669572612, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5020796591320249, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.287316585533201, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.7296027179089695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26960002356438817, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4099401110564265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9771332261343211, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8172742899376895, enabled: true}
  - id: 6395
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.203978451241655, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.054479431825718, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6309555803490663, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.023332364741614, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.455568580364563, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4805186546563203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8892802243246674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.144220452027247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5585842353585224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 6396
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.09565652039787, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9221762924418319, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0447550570546034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.023332364741614, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.506132013016759, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7763338275242297, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.01548807441018829, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.364037961004981, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.3033918731575342, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3915544229187704, enabled: true}
  - id: 6397
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8844712513136563, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.85058245925548, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5100303332009926, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2046846613033544, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.007535756753369, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.078198597859942, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.01548807441018829, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.582655700135741, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6303875500644243, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3654367197177397, enabled: true}
  - id: 6398
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.4442809436669313, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0662876081560646, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5899779147880264, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0529796604841006, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.5442153028130665, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4805186546563203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8818213735646081, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4099401110564265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3332603369889127, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4360740098539326, enabled: true}
  - id: 6399
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3490099124298656, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1853675665976335, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0447550570546034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.05286789662931923, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.726167360774014, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.340471911488494, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8892802243246674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3817090629591224, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5585842353585224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 29
    created: 0
    members: [6300, 6302, 6304, 6308, 6309, 6313, 6315, 6322, 6325, 6326, 6329, 6334, 6335, 6336, 6338, 6341, 6342, 6345, 6346, 6347, 6353, 6355, 6356, 6357, 6360, 6362, 6365, 6377, 6383, 6385, 6388, 6389, 6390, 6393, 6396, 6399]
    representative:
      id: 6299
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.2676250425562925, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.2998704688467733, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.1230635743196001, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.7571758707862735, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -3.110729503043685, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.3696155440377553, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.3306703472351853, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.6728315800472663, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.9406301846054, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.6300421648157741, enabled: true}
  - id: 12
    best_fitness: 1.0582569157902242
    last_improved: 59
    created: 59
    members: [6301, 6303, 6305, 6306, 6307, 6310, 6311, 6312, 6314, 6316, 6317, 6318, 6319, 6320, 6321, 6323, 6324, 6327, 6328, 6330, 6331, 6332, 6333, 6337, 6339, 6340, 6343, 6344, 6348, 6349, 6350, 6351, 6352, 6354, 6358, 6359, 6361, 6363, 6364, 6366, 6367, 6369, 6370, 6371, 6372, 6373, 6374, 6375, 6376, 6378, 6379, 6380, 6381, 6382, 6384, 6386, 6387, 6391, 6392, 6394, 6395, 6397, 6398]
    representative:
      id: 6245
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -4.203978451241655, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.8700023286080723, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.6019817361808308, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.4457715697959882, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.3738299998986623, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.7763338275242297, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.8892802243246674, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.1892877044816896, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.8252537434144056, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.517843306875295, enabled: true}
  - id: 15
    best_fitness: 0
    last_improved: 63
    created: 63
    members: [6368]
    representative:
      id: 6368
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.036029077070314885, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.070126222845091, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.8734768861682902, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.6324904108428469, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -4.76911280282617, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -4.291549580131981, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.4194470698380828, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.045934708874337, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.9665471873365223, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.215037921985779, enabled: true}
champion:
  fitness: 10
  generation: 29
  genome:
    id: 2957
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3490099124298656, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9221762924418319, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0447550570546034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6703455032741372, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3738299998986623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7763338275242297, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8892802243246674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3597636203746208, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5585842353585224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
history:
  - [0, 1.3598462469663368, 0.024982898226582485, 0.1755706327705922, 0, 85, 1, 6, 10, 0]
  - [1, 2.8468067175749656, 0.04240613044431091, 0.3126410292784676, 0, 145, 1, 6, 10, 0]
  - [2, 2.8468067175749656, 0.03901930158695464, 0.28936645200230504, 0, 200, 1, 6, 10, 0]
  - [3, 2.8468067175749656, 0.04107781588389772, 0.295868127026397, 0, 300, 1, 6, 10, 0]
  - [4, 2.8468067175749656, 0.03933006421731058, 0.2897099088372028, 0, 400, 1, 6, 10, 0]
  - [5, 2.8468067175749656, 0.040987940238242856, 0.2961285582533468, 0, 500, 2, 6, 10, 0]
  - [6, 2.8468067175749656, 0.05134102998004509, 0.3049666674517791, 0, 600, 1, 6, 10, 0]
  - [7, 9.999938964013511, 0.2173143535638753, 1.1746969885647525, 0, 794, 2, 6, 10, 0]
  - [8, 9.999938964013511, 0.1351940029294952, 1.0277702269925781, 0, 800, 1, 6, 10, 0]
  - [9, 9.999938964013511, 0.13739737444828948, 1.0364233016950355, 0, 900, 1, 6, 10, 0]
  - [10, 9.999938964013511, 0.14468061438003715, 1.0526882136860676, 0, 1000, 1, 6, 10, 0]
  - [11, 9.999938964013511, 0.2244139525818159, 1.1437045248611306, 0, 1100, 2, 6, 10, 0]
  - [12, 9.999938964013511, 0.20816386335839915, 1.1768556439172366, 0, 1200, 1, 6, 10, 0]
  - [13, 9.999938964013511, 0.18876416939064244, 1.0922002102515418, 0, 1300, 1, 6, 10, 0]
  - [14, 9.999938964013511, 0.22051932232072843, 1.1724519513944835, 0, 1400, 1, 6, 10, 0]
  - [15, 9.999938964013511, 0.2945881761584521, 1.2827358201428534, 0, 1500, 1, 6, 10, 0]
  - [16, 9.999938964013511, 0.4196765296124753, 1.5842238982489425, 0, 1600, 1, 6, 10.01, 0.01]
  - [17, 9.999938964013511, 0.21057643590356828, 1.1868940687924514, 0, 1700, 1, 6, 10, 0]
  - [18, 9.999938964013511, 0.12740239946791848, 1.003000477388362, 0, 1800, 1, 6, 10, 0]
  - [19, 9.999938964013511, 0.16480748321731184, 1.0584601860218563, 0, 1900, 1, 6, 10, 0]
  - [20, 9.999938964013511, 0.2096725616925569, 1.234866098058693, 0, 2000, 1, 6, 10, 0]
  - [21, 9.999938964013511, 0.18251852264578175, 1.0243896625399194, 0, 2100, 1, 6, 10, 0]
  - [22, 9.999938964013511, 0.2188767721142298, 1.1245774915980222, 0, 2200, 1, 6, 10, 0]
  - [23, 9.999938964013511, 0.3040448546841992, 1.213053505949258, 0, 2300, 1, 6, 10.01, 0.01]
  - [24, 9.999938964013511, 0.2758629564278993, 1.2625460824826726, 0, 2400, 2, 6, 10, 0]
  - [25, 9.999938964013511, 0.35871839976675846, 1.589303989564794, 0, 2500, 1, 6, 10.01, 0.01]
  - [26, 9.999938964013511, 0.33501837238868937, 1.379940045704262, 0, 2600, 1, 6, 10, 0]
  - [27, 9.999938964013511, 0.40973805440523514, 1.5575370908962274, 0, 2700, 1, 6, 10, 0]
  - [28, 9.999938964013511, 0.33963271821661833, 1.2968284137167663, 0, 2800, 2, 6, 10, 0]
  - [29, 10, 0.28117658091923414, 1.422943095154963, 0, 2957, 1, 6, 10, 0]
  - [30, 10, 0.5115817990670876, 1.5691858499515081, 0, 3000, 1, 6, 10, 0]
  - [31, 10, 0.4386364368885504, 1.7241429333500946, 0, 3100, 2, 6, 10, 0]
  - [32, 10, 0.39790322955358776, 1.3183820051349815, 0, 3200, 1, 6, 10, 0]
  - [33, 10, 0.6920644375747298, 1.7315285548545485, 0, 3300, 1, 6, 10, 0]
  - [34, 10, 0.6111616650653383, 1.8698941477182187, 0, 3400, 1, 6, 10, 0]
  - [35, 10, 0.4999212691187088, 1.4561875913953375, 0, 3500, 1, 6, 10, 0]
  - [36, 10, 0.7775712862071376, 1.8660498995373715, 0, 3600, 1, 6, 10, 0]
  - [37, 10, 0.7644281982055797, 1.9745415823105117, 0, 3700, 1, 6, 10, 0]
  - [38, 10, 0.4209085302664747, 1.3865270137305832, 0, 3800, 1, 6, 10, 0]
  - [39, 10, 0.4205819880382636, 1.3047949636485532, 0, 3900, 1, 6, 10, 0]
  - [40, 10, 0.3872471996741514, 1.2886906262973443, 0, 4000, 1, 6, 10, 0]
  - [41, 10, 0.6439262938803257, 1.5520680311091277, 0, 4100, 1, 6, 10, 0]
  - [42, 10, 0.8412623088151728, 2.16464573052321, 0, 4200, 1, 6, 10, 0]
  - [43, 10, 0.6515215422754312, 1.7847763931045475, 0, 4300, 1, 6, 10, 0]
  - [44, 10, 0.6741015844304736, 1.717113392207628, 0, 4400, 1, 6, 10, 0]
  - [45, 10, 1.1858538937095389, 2.3801000109184622, 0, 4500, 1, 6, 10, 0]
  - [46, 10, 0.6195789151163748, 1.6302824878767053, 0, 4600, 1, 6, 10.02, 0.02]
  - [47, 10, 0.8283070001495031, 2.03819276603855, 0, 4700, 1, 6, 9.96, 0.01]
  - [48, 10, 0.9879994692522106, 2.122701071197295, 0, 4800, 1, 6, 10, 0]
  - [49, 10, 0.7945423042067326, 1.868376586617659, 0, 4900, 1, 6, 10, 0]
  - [50, 10, 0.5646197456798108, 1.553597193683771, 0, 5000, 1, 6, 10, 0]
  - [51, 10, 0.7293892731404619, 1.8331849344157143, 0, 5100, 1, 6, 10, 0]
  - [52, 10, 0.895813766511575, 2.1855315368564714, 0, 5200, 1, 6, 10, 0]
  - [53, 10, 0.7548480604028863, 1.9865488540643534, 0, 5300, 1, 6, 10, 0]
  - [54, 10, 0.8276927583617778, 2.0721855416569976, 0, 5400, 2, 6, 10, 0]
  - [55, 10, 0.6911129471881289, 2.001537317832303, 0, 5500, 1, 6, 10, 0]
  - [56, 10, 0.9159648677922074, 2.0609589291738026, 0, 5600, 3, 6, 10, 0]
  - [57, 10, 0.7161203645285487, 1.8295920827654109, 0, 5700, 2, 6, 10, 0]
  - [58, 10, 0.7082539591264798, 1.9058759453370562, 0, 5800, 2, 6, 10, 0]
  - [59, 10, 0.8872612816863515, 2.162133120301925, 0, 5900, 2, 6, 10, 0]
  - [60, 10, 0.703359687670504, 1.5468144869044533, 0, 6000, 3, 6, 10, 0]
  - [61, 10, 0.553070931714258, 1.525497444005438, 0, 6100, 3, 6, 10, 0]
  - [62, 10, 0.5201823316784565, 1.5101467089167127, 0, 6200, 3, 6, 10, 0]
# checksum fnv1a64 e7a15ed03a750ca7
