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

rng: 8799300281697477922 12892856519656813985 4095147917085674864 10078246713060752852 1433537917470711357 16810747178017893225 7030180501130188960 4731926557624625941 13667656038035144913 13484141726356489291 10877573616624298128 9151972089729204766 4388703595458414633 4786661104236471985 456527024371999559 2742315825437273707 10058355207126270246 11120323170177088053 8170661310210041894 5459126967383331268 6231788484263855708 5001889999697445177 4138469132260279815 13659891339314234380 16636607589827179258 14371558471303563851 4065656577756550604 8008015720050914221 8227377672042623931 17245494879941481751 11204956479944005580 9935329812460585888 16365797903432789348 1779970712944786746 16165076388659725824 17114732832546132763 2945865950842058558 5870368250752071121 6980835156826165572 4067459915105428686 2015293810892825429 9179625719780269053 11390043367148461547 7477393562555582863 17568041801831460346 17349104315523897634 5709436851832150442 9259224345142199753 14613273718257192603 8594498224327803231 3264266624974648765 9719587399732288152 6334559819450844818 2031969588717600681 1498392493713629629 10571832617487997862 5645409383322161836 11517623156297429529 15181780897301684635 9558434584772479409 16011272810109711176 17104016749517736220 5867730039583528650 3253777971838834779 10944021477621645163 5898086991681323618 8613319269410024699 2333095772302348006 9402827160345053875 16180197771682103110 17121062378060967477 10491707485159559629 5854583864270008513 453282977213705925 8389641187734077284 9070744217557498095 16353280709113881798 4689042827299552953 9385943121986740575 2275837454764549281 11564527217752508659 14438026919176941012 7947624669371602975 517788990551938851 7883083338378557447 2615559218380243343 14799445872960850808 14498729054093614832 12965000842153354905 5192046061703312889 1256224113188702054 16449204768582443646 12719611681980684016 5261962351129904505 3812767296454294759 4657503606701609093 5597453145745219429 7834857198387473240 10435272340606748152 13764405198816133011 1407782858976877765 11757443283761511725 6403563604015862671 19399796883709063 2034981441674541303 5397586883242714873 4252649499169399291 1529146119509677371 15359801829059375297 17565586947549895524 16742218460101385382 2547359442792906546 6351693909511177397 16995593497809689451 3811542688114399974 9540258207272452336 15901787786337778714 8301705272697152667 2185262908060276666 7120426533278333828 14909715367551779365 4728014969315985994 12802435325957078455 5816244573026942181 11567451100456684217 3544780432277556218 2239025840007931179 4193583258889454181 3811845738376426576 6794391208746897072 15408065405872430213 10113110062049565679 15930689182332556145 16358724138100304314 5829205856933273134 16207164342753657498 9937952246433493201 17196170474596057855 11040960387101666556 1940565679864375170 15647221041206708245 7367175650053443329 15891770780465606598 11907039980524509640 18148232695331570719 4530628918057016723 5040284555245235027 4986134811067603477 18242207161118566804 16088737737673415058 9466674132561518668 1874664964531471347 12607664839045122632 3389436158123011427 7721019449504622083 13050457335868798235 5429247412025243392 6694242157361947269 4757625654989158968 13459527857151538872 11187434332138874953 9822576197837062613 4048172236910665742 8308859899050123735 14644166846338969996 3680319724285954740 6992295779394993250 2139576603791802608 3765502315578489317 11745033800095272440 5109438751707692287 12135314100388013658 11829637679487416579 10055075194389154041 10902619205086639775 14399117059265754012 3097495726803329064 13490182862279352954 10271445596472352920 13580031741361595003 7464415607223765565 6909237974823246490 16059724500351863224 4033288077951716764 10839836461383710754 2165044044041651882 18403556676415737379 15701387636498509166 15773148359561174471 15718288621792801251 15544787655889050800 2384865694079233132 2306109089505275920 8028188565386243795 8765810131576307923 11192096735675685763 5973819802026510039 4104269716902448899 7132451084849935865 8276179401004714862 9858252798928572660 3255728399782264064 1433466889199280209 1512472069799766418 16874207940140884106 7181329322814973857 11138805478542705263 14950285693905589132 8655704573663259172 14482487073424381854 8528679075967752406 5800817295744800159 15634701833218286480 8419835009065854592 2958858025944635435 17593936317648257877 2693687630559391232 11793397997385680159 13967527678152068847 11530928448205950622 13874204029831989489 9071242118690452992 13434361252469921289 14255233998526417747 14135504986066111224 1190417552964902491 17188318373703239836 857321948674514011 13326338793603537968 2861155730458296217 15571624803579187804 17626714111723399342 12140360579002317880 16060651930042814276 15188595207040494655 4019744145665913369 17912371770309303114 1125299988813188348 16675299710561650567 18136740743021816265 1413154006281162159 3894547093291180295 3248389490797288948 11787104670917086910 16014844028311967047 1391139217151088133 16805429992844255011 11649629979699105722 1287201063559146082 12252836363911710417 1647814313828688908 10377734850742701599 10011159566638046132 15444612519338761362 2230224859157537223 10596115884317372444 2948991671793867340 15713926793469341499 12763133796944098692 1145661881726959085 6859981694370522732 9004493782908850318 7426817585027574664 12817490811336739243 14226079110359759571 8434525153464536641 6877960573886983 12689146185576133691 11432888737827067335 3222603902761116453 16152792223754621988 5362502048930674190 6742971411379300273 15543799297664279919 6049704025595334154 949045138436750587 9510404719765907578 4992641426531194000 6390277965055489234 5838995404390635842 7689668508165431627 12737368702132168002 12739456085103673029 7174298275107559794 7543999759029850115 17569300470531080326 9456681014944650784 15423534052735600573 17154653567764887771 13095877691954862001 1952035457036510842 6604437784535652978 16273658121529855510 14660946590398990973 7885035506920534026 17594324512465656119 15605747866249637945 12050015255597835152 5849359813683918332 12858128492151983519 4408406971367807167 13833146903238058598 15307886870577881627 7003357236971645430 9341844446731676313 14150002917133980969 14648507906510832307 3715302114989450466 632921968501452749 4210400827417108239 13799432423956030413 9681578751725463434 309
next_genome_id: 10100
next_species_id: 152
threshold: 6
innovations:
  next_node: 12
  next_innovation: 26
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 10, 22], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 9, 20], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 11, 24], [9, 8, 21], [10, 7, 23], [11, 7, 25]]
  splits: [[0, 7, 10], [1, 8, 9], [4, 7, 11]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8760320170594058, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.26661234236530795, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7967563922960381, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.1808767497173234, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8574256156279689, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.045537762372025836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.8962376272650645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5642289886755265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.252860311264931, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9411253802994477, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4103673714398948, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4682537867237673, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9800251657367156, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.07379788033266621, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3008393875370585, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.24154117240547163, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1508795438616548, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9290464989799092, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.6925571298795328, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7228159145446296, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8760320170594058, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.26661234236530795, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5665865021964256, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.1808767497173234, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8574256156279689, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2372087782107607, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23468527223675406, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5642289886755265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6112710274436863, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9411253802994477, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4103673714398948, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4682537867237673, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6098297408283251, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.07379788033266621, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3008393875370585, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.24154117240547163, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5288279391598805, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9290464989799092, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.6925571298795328, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6460268642384563, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8760320170594058, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.26661234236530795, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7967563922960381, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.1808767497173234, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8574256156279689, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.045537762372025836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.8962376272650645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5642289886755265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.252860311264931, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9411253802994477, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4103673714398948, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4682537867237673, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5894431611462667, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.07379788033266621, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3008393875370585, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.24154117240547163, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1508795438616548, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9290464989799092, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.6925571298795328, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7228159145446296, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8760320170594058, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.26661234236530795, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7967563922960381, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.1808767497173234, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8574256156279689, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.12239009673272933, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.43772447970818, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5642289886755265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.46027878238786324, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7219606693987712, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4103673714398948, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2238760938701214, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9800251657367156, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.07379788033266621, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4965667189264098, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.24154117240547163, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9086460290840526, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.4578193803588335, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.6925571298795328, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7228159145446296, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8760320170594058, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.26661234236530795, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7967563922960381, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.1808767497173234, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.973230300948095, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.045537762372025836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.8962376272650645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.005391010393158, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.252860311264931, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9411253802994477, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4103673714398948, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8977731135917472, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9800251657367156, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.08309317523757816, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3008393875370585, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1773077575427804, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1508795438616548, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.12264974995379, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.6925571298795328, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7228159145446296, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8342052648780398, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.20761967701554157, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5126781980367988, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.072023721877192, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8574256156279689, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.045537762372025836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.43772447970818, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5642289886755265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.22977227458757, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.578397926962238, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4103673714398948, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4682537867237673, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9800251657367156, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2353282266927126, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1042760555505631, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.24154117240547163, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1508795438616548, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.1946771638781404, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.6925571298795328, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2139183500780695, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2554078412129153, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.533010694708248, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7967563922960381, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.1808767497173234, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8574256156279689, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.045537762372025836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.8962376272650645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5642289886755265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2455655136551815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.199536229843352, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4103673714398948, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4682537867237673, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9800251657367156, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.07379788033266621, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.39919506625135126, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8623825010007857, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1508795438616548, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1224466236880866, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.6925571298795328, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7228159145446296, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8342052648780398, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.26661234236530795, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09970378426278514, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.072023721877192, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8574256156279689, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.25729935158322764, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.43772447970818, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9289948127747676, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.252860311264931, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.522252616370467, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3187706871875617, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4682537867237673, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9800251657367156, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.06389858737704213, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3008393875370585, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9409202967561467, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9086460290840526, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.4578193803588335, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.6925571298795328, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2139183500780695, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.013559362020079, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.045273812293458726, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7967563922960381, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.1808767497173234, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8574256156279689, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.045537762372025836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.8962376272650645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.353364407234873, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.252860311264931, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.48598937002748094, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4103673714398948, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4682537867237673, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9800251657367156, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.07379788033266621, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1512988034197829, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.24154117240547163, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1508795438616548, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9290464989799092, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.6925571298795328, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7228159145446296, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8342052648780398, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8072551069237925, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5126781980367988, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.072023721877192, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8574256156279689, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6635590271160752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.43772447970818, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5642289886755265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.252860311264931, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.522252616370467, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4103673714398948, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4682537867237673, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9800251657367156, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.07379788033266621, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3008393875370585, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6738077656459927, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0653744821072269, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.4578193803588335, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.6925571298795328, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.37375897549735, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8760320170594058, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.26661234236530795, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7967563922960381, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.1808767497173234, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8574256156279689, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.11430157105259114, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.8962376272650645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5642289886755265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7637936039923212, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0050762440945995, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4103673714398948, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4682537867237673, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9800251657367156, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.28402847108779433, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3008393875370585, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6738077656459927, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1508795438616548, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.4578193803588335, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.647764885841294, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2139183500780695, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8342052648780398, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.26661234236530795, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7967563922960381, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.9439801483402217, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8574256156279689, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.36896234192663513, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.8962376272650645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5642289886755265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.252860311264931, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9411253802994477, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6903352603945114, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4139993329624543, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9800251657367156, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.07379788033266621, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3008393875370585, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.24154117240547163, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1508795438616548, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.0205606852506475, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.3552207651912855, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8453322052546077, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3149175002947016, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.26661234236530795, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7967563922960381, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.1808767497173234, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.629588204073781, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.016088269603694, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.43772447970818, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5642289886755265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.252860311264931, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9411253802994477, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.741593337856174, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5454691350416131, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9800251657367156, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.07379788033266621, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3008393875370585, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6738077656459927, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8699419234085761, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.4578193803588335, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.8830589158181987, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2139183500780695, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8553491479795245, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04649665659753377, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5741519275515137, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.4999041581871335, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8574256156279689, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0147043724804863, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.8962376272650645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5642289886755265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.252860311264931, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9411253802994477, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4103673714398948, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4682537867237673, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.141536800769635, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.544628939521779, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3008393875370585, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.24154117240547163, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.406305246637363, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9290464989799092, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.6925571298795328, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7228159145446296, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7291950616833511, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.26661234236530795, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5126781980367988, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6655255224994434, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8574256156279689, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.25729935158322764, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1453724880186804, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5642289886755265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.252860311264931, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.522252616370467, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4103673714398948, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4682537867237673, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9800251657367156, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.07379788033266621, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3008393875370585, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6738077656459927, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9086460290840526, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.4578193803588335, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.335453790073865, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7364907681043219, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8342052648780398, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.26661234236530795, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7967563922960381, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.1808767497173234, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1898541282723234, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.25729935158322764, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.8962376272650645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.406025616891773, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.252860311264931, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9411253802994477, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4103673714398948, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4682537867237673, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.42953376164237334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.07379788033266621, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3008393875370585, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.24154117240547163, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1508795438616548, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.4578193803588335, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.6925571298795328, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2139183500780695, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.697863072183985, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.89104145792843, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2503162055796753, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.25884871254849, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.078531085358529, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6126666163223398, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1288907127024248, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19649315529234657, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.412329390701819, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7445959986200793, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.981782978986888, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.0468195065864925, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.6800772669155046, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7199713486312904, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.028557615662395897, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.29549718942640946, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2692808737009915, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0631246163179644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.54600458895263, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5382027038339965, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.697863072183985, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7425592005078013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2503162055796753, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.0985687470481835, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.078531085358529, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6126666163223398, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.22938355534944588, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19649315529234657, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.162392635663791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7445959986200793, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.981782978986888, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.0468195065864925, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6722973354869322, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.26678019973133815, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6720331495109693, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.37950192736178945, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1778087176278728, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0631246163179644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.451039047193845, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5382027038339965, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.697863072183985, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.89104145792843, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2503162055796753, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.88776689595667, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.078531085358529, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6126666163223398, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.22938355534944588, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19649315529234657, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.903328115162263, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7445959986200793, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.8278577800739484, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.0468195065864925, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.6800772669155046, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.03763991432354874, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.028557615662395897, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.29549718942640946, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.03158476721413457, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0631246163179644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.451039047193845, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.011170273978739, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24514048016420997, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.021391516181473, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2503162055796753, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.349690975968115, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.078531085358529, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6126666163223398, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.22938355534944588, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19649315529234657, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.412329390701819, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7445959986200793, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.146219779353894, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.0468195065864925, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9537625432083572, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.12678968758294276, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6720331495109693, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.06847364607675854, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.019704721520033393, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0631246163179644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.230835827443104, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5382027038339965, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.697863072183985, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.07063966177292791, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2503162055796753, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.25884871254849, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.078531085358529, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6126666163223398, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1288907127024248, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07884406594872341, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.7319669557259507, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7445959986200793, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.8358752676548677, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.0468195065864925, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0475168366784722, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7199713486312904, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.028867783094938405, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.29549718942640946, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2692808737009915, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0631246163179644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.021515055689179, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3436167205970342, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.697863072183985, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7322083038247886, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6368220109897949, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.88776689595667, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3482993286772853, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7639122200281641, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.007114844246918078, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9762632623860852, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.412329390701819, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4097475283508989, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.981782978986888, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.457990526131594, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.6800772669155046, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.03763991432354874, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6332070659628071, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.37950192736178945, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.019704721520033393, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0631246163179644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.451039047193845, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5382027038339965, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.697863072183985, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6472731009195491, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2503162055796753, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.5377304403332355, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.078531085358529, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6126666163223398, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1288907127024248, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19649315529234657, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.412329390701819, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7445959986200793, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.981782978986888, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.0468195065864925, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5694671986353785, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7199713486312904, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3355823110628079, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.29549718942640946, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.07039908039712545, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0631246163179644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.54600458895263, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.11866918215061917, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.697863072183985, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.89104145792843, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8819927822577394, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.25884871254849, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.078531085358529, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.05316338893473738, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1288907127024248, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19649315529234657, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.2120393743588966, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8502203028794064, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.9589138103512274, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.0468195065864925, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.6800772669155046, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7199713486312904, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.03488846650776, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.29549718942640946, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2692808737009915, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7064804820940029, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.1254827098447535, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5382027038339965, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.697863072183985, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.89104145792843, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2503162055796753, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.88776689595667, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.078531085358529, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6126666163223398, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1288907127024248, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19649315529234657, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.412329390701819, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7445959986200793, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.981782978986888, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.0468195065864925, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4410863221745853, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7199713486312904, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.028557615662395897, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.37950192736178945, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3707600692946783, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.12575086817512224, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.54600458895263, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5382027038339965, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2780093944607719, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8141341574703598, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7225644387709641, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.472844651371288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6710923993105748, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2103405805928117, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2610325104544007, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10742922076282635, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.755995138627459, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0946017847218585, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.42527790858168024, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8065070537928416, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.24829488846242428, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9280104563730758, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7951865439283394, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.837159850720051, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.270789025919373, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6870319675363212, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -5.734133622632312, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.25146907376635697, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7999392332047809, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9043937673553859, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7225644387709641, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9858056041851453, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6710923993105748, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2103405805928117, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2610325104544007, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10742922076282635, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5709999079160277, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.32105710708441815, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.42527790858168024, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3702938574608514, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.024973117353275065, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9280104563730758, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4336821888593367, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7675961331938193, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.270789025919373, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6870319675363212, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -5.734133622632312, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.25146907376635697, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2780093944607719, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8141341574703598, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4339045391138721, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5372845607049546, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.45624695047787456, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2103405805928117, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1376977238145587, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.12231068749107972, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7690418073731047, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8828329464644599, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19786301983966859, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1755220586311486, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6987905028831289, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1877627064763399, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.47031664634415915, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.476401233879129, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.270789025919373, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3822130998883597, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -5.734133622632312, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.47799094366188766, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2780093944607719, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3769801285926946, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.08498498573183715, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8256879163223221, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2719594042463137, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.843626748457714, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0135218430211714, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.12231068749107972, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2148900127227984, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4896904668034061, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9690688879953882, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8065070537928416, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6987905028831289, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.527494953282631, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2258031165316733, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8249773512136875, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.25516722138858433, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6870319675363212, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -5.734133622632312, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6807532151602147, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2780093944607719, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8141341574703598, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7225644387709641, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.472844651371288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6710923993105748, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.26579862830821926, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2610325104544007, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6258848417755336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.755995138627459, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0946017847218585, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.42527790858168024, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8065070537928416, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.24829488846242428, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9280104563730758, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6467685266407408, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.837159850720051, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.270789025919373, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6870319675363212, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -5.734133622632312, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.13076674036753078, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2780093944607719, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.185860819796244, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.673815288619689, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5372845607049546, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.45624695047787456, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2103405805928117, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.503591723715012, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.12231068749107972, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7690418073731047, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2436405305076317, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19786301983966859, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3657396441382467, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6987905028831289, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9280104563730758, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7783543284934317, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.476401233879129, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.270789025919373, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3822130998883597, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -6.431557459337207, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6807532151602147, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2780093944607719, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8141341574703598, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8084425333282647, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.40327416383009473, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9705817301039542, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5065659121934775, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.98441196805335, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.12231068749107972, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.4367003065761454, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4896904668034061, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19786301983966859, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8065070537928416, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6987905028831289, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5450334655562985, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2914499343522432, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.6231681732733474, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.25516722138858433, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6870319675363212, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -5.734133622632312, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6653127962760831, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2780093944607719, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7294750914864069, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7225644387709641, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.472844651371288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4394581741656454, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2103405805928117, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1376977238145587, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10742922076282635, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.755995138627459, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5615247571627977, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19786301983966859, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7787160006443509, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.24829488846242428, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9280104563730758, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4181034016824401, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.837159850720051, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.270789025919373, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1344875714139615, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.40999155134817244, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.25146907376635697, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2780093944607719, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8141341574703598, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4339045391138721, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6215435608259587, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.45624695047787456, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5065659121934775, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1376977238145587, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.12231068749107972, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.347316919427331, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4896904668034061, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19786301983966859, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9723553085635213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6987905028831289, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8625160832835638, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5726796631666983, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.800260940538259, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.19083383111216126, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6870319675363212, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -5.734133622632312, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.170806430593197, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2780093944607719, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8141341574703598, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7225644387709641, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8724285116595742, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2635429685571062, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2103405805928117, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.547473528798824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.114506366437468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.755995138627459, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0946017847218585, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.42527790858168024, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3742364143705308, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.24829488846242428, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9280104563730758, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7951865439283394, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.626705775507619, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.270789025919373, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8645579508760224, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -5.734133622632312, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.25146907376635697, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9852494714634215, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.914956841625623, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0417373564054038, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.8848739855131145, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6868677422444058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5726817227373544, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.7393276517797664, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7090033359066479, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2165689345617934, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.3344340131251595, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3296706698343073, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6268385277512643, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5675353863796264, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.21203271151318936, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3313025866166384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8149331768397635, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.725217579781795, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.46233574022485596, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.10048025975648611, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.713259036978482, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9852494714634215, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.914956841625623, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4893720324484825, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.8743176627818148, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6868677422444058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6823333749435928, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.649800725780357, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.898217634189408, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.063500156507152, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.3344340131251595, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3296706698343073, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6268385277512643, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5675353863796264, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.21203271151318936, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3313025866166384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8149331768397635, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.725217579781795, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.46233574022485596, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8250512197641838, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.49211079730969065, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.553179840148687, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.914956841625623, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.842899727188709, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.8743176627818148, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6868677422444058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8900599850599072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.6981204544333295, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7090033359066479, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2017689935479021, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.3344340131251595, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3881637632195797, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6268385277512643, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4780972883678736, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.21203271151318936, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3313025866166384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8149331768397635, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5589154275691823, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.46233574022485596, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7671450463383431, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.713259036978482, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9852494714634215, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.914956841625623, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.842899727188709, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.8743176627818148, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8464109339078714, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08035762466422947, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.649800725780357, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7090033359066479, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.063500156507152, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.3344340131251595, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3296706698343073, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6268385277512643, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.02735173423821724, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.21203271151318936, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3313025866166384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8149331768397635, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.725217579781795, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.46233574022485596, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8250512197641838, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.713259036978482, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3200010084780296, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.914956841625623, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.842899727188709, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.4072891040686137, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8125201663021697, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8900599850599072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.649800725780357, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7090033359066479, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.063500156507152, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.6624419645230955, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3296706698343073, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6268385277512643, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5675353863796264, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.21203271151318936, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3313025866166384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8149331768397635, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.725217579781795, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.46233574022485596, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8250512197641838, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.003047919502581542, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9852494714634215, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.914956841625623, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.842899727188709, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.8743176627818148, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6868677422444058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20981903865487694, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.649800725780357, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8316877943842856, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.063500156507152, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.3344340131251595, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3296706698343073, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6268385277512643, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5675353863796264, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.21203271151318936, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3313025866166384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0965850932038848, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.725217579781795, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.46233574022485596, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8250512197641838, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.027708243204292993, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9852494714634215, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.914956841625623, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.842899727188709, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.8743176627818148, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6868677422444058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8900599850599072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.649800725780357, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.719467101264286, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.063500156507152, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1842286470932937, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3296706698343073, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.898279221925096, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8667218869109407, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.21203271151318936, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3313025866166384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8149331768397635, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.40923209733811794, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.46233574022485596, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8250512197641838, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.713259036978482, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9852494714634215, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.914956841625623, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.842899727188709, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.8743176627818148, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6868677422444058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8900599850599072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.649800725780357, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7090033359066479, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.063500156507152, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.3344340131251595, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2358374472303544, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6268385277512643, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5675353863796264, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.21203271151318936, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3313025866166384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4033580880096516, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09210973876891781, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2706091047062191, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8250512197641838, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.713259036978482, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9852494714634215, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.914956841625623, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5207787184631487, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.8743176627818148, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6868677422444058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8900599850599072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.649800725780357, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.672872204563281, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7151986098581602, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.3344340131251595, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3296706698343073, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8296926538541981, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5675353863796264, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9060259167918229, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3313025866166384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8149331768397635, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.725217579781795, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.39742112589897965, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8250512197641838, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.713259036978482, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7581565899821098, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.914956841625623, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.842899727188709, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.207657076142929, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6868677422444058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8900599850599072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.649800725780357, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7090033359066479, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.090704724899628, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.3344340131251595, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3296706698343073, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6268385277512643, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5675353863796264, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1690181065515906, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3313025866166384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8149331768397635, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7088732101206223, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4373245292894756, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8250512197641838, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.713259036978482, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9852494714634215, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.091874173585967, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.842899727188709, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.8743176627818148, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6868677422444058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8900599850599072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.649800725780357, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7090033359066479, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9427574559906549, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.3344340131251595, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3296706698343073, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6268385277512643, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5675353863796264, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.21203271151318936, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3313025866166384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8149331768397635, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.725217579781795, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.46233574022485596, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8250512197641838, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.713259036978482, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9852494714634215, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.914956841625623, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.842899727188709, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.159462423972607, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6868677422444058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8900599850599072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.649800725780357, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7090033359066479, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.063500156507152, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.330884454699544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3296706698343073, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6268385277512643, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5943530627877783, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.21203271151318936, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3313025866166384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8149331768397635, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.725217579781795, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.46233574022485596, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5436154336717722, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.713259036978482, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9852494714634215, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.914956841625623, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.842899727188709, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.8743176627818148, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4679301330854502, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8900599850599072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.649800725780357, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.677297601709298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.063500156507152, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.819411459078741, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8009766443593068, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6268385277512643, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5675353863796264, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.28766928141763787, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3313025866166384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5571728143468546, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.725217579781795, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.46233574022485596, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8250512197641838, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6945921142120811, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9852494714634215, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.8374348696632046, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.842899727188709, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.8743176627818148, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6868677422444058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8900599850599072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.07229171993773154, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7090033359066479, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.063500156507152, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.048498492355129263, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3296706698343073, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6268385277512643, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5675353863796264, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.21203271151318936, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3313025866166384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8149331768397635, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.725217579781795, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.009436741844885, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.008168139954634612, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7337073444400116, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.03732175036966723, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.914956841625623, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.842899727188709, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.5425738846399377, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6868677422444058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8900599850599072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.649800725780357, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7090033359066479, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.063500156507152, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.3344340131251595, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3296706698343073, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6405370002938128, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5675353863796264, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.21203271151318936, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0777894248455757, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8149331768397635, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.725217579781795, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.46233574022485596, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8250512197641838, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.713259036978482, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3395583314126771, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.914956841625623, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.784472530856822, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.8743176627818148, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6868677422444058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8900599850599072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.649800725780357, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7090033359066479, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.4484112940364016, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5918955249541777, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6206445629015154, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6268385277512643, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08718453095724199, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.21203271151318936, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3313025866166384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8149331768397635, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6619354381701502, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.46233574022485596, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8250512197641838, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.713259036978482, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2968563509028579, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7158683361522526, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09931175948549434, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2720857266507715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5072657479277594, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.34788340015772834, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12167108626865852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1220735708311391, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8557922480068758, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6381132809612858, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.18468749796848138, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.069914950650403, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3198906956982477, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.11344653556107506, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5871941459658339, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5602437168729695, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6217307634592535, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3502342390561217, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2804803347047393, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.750688873752396, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.24222105182220766, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7158683361522526, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09931175948549434, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2720857266507715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.661806015363255, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.34788340015772834, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09564310921173341, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8373997908662592, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8557922480068758, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7051250705981627, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.816945551579625, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.069914950650403, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3198906956982477, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.11344653556107506, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7005870289835618, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7727069192567284, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2379293412493662, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3205139101000345, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.3560156371985275, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.750688873752396, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6384917893414284, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7158683361522526, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09931175948549434, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2720857266507715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5072657479277594, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.34788340015772834, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12167108626865852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1220735708311391, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.03424913888247494, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5026788662925509, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.18468749796848138, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.1543769451623964, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3198906956982477, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.11344653556107506, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5871941459658339, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5602437168729695, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5431986867093228, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3502342390561217, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2804803347047393, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.4666965339145674, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9366237036806371, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8057647532879071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.209968407870803, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.324509310999541, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.014348341994299053, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6383242501897703, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.021698821205388574, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09375771478007301, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14440624749042696, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.27418234623615134, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9164796974355581, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.923649710782423, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9159887047707682, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8092820583988328, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7488814699222777, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8506802821806425, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5446634786458878, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7595275972230895, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.906552597432788, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0542574892951861, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9366237036806371, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8057647532879071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.209968407870803, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.324509310999541, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.346746185772485, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2582810517740702, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.021698821205388574, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09375771478007301, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14440624749042696, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.27418234623615134, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9164796974355581, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.923649710782423, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9159887047707682, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.001146242631058, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7488814699222777, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8506802821806425, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5446634786458878, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7595275972230895, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.08693988868213154, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5300369513835465, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.554055936498174, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8057647532879071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.209968407870803, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9122735244020168, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6492575126456515, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6383242501897703, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.021698821205388574, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09375771478007301, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.12037165843118004, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.04814102083616237, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4006506272515689, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.020497583649340595, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9159887047707682, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8092820583988328, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5420938471448138, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8506802821806425, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5446634786458878, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3760060396499641, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1480969922484625, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0542574892951861, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9366237036806371, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8057647532879071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.209968407870803, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.324509310999541, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.014348341994299053, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6780632542557854, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3017208217409391, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09375771478007301, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14440624749042696, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.27418234623615134, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9164796974355581, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.923649710782423, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9159887047707682, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7022088838717031, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1103170189834324, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8506802821806425, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.45306046115210197, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7595275972230895, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.851644470909794, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0542574892951861, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9366237036806371, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3947579272028694, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.209968407870803, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.324509310999541, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.014348341994299053, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6383242501897703, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08983413390153605, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.09206455699183512, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14440624749042696, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5503389222194308, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9164796974355581, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.923649710782423, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9159887047707682, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8092820583988328, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7488814699222777, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9858287463842472, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5446634786458878, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7595275972230895, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.906552597432788, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0542574892951861, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.681139553373027, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8057647532879071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.209968407870803, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9122735244020168, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5114640140858753, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9998468660930309, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.021698821205388574, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09375771478007301, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.12037165843118004, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4163251895041017, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6546053047788547, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4575407013951858, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9159887047707682, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.1352685150282218, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5420938471448138, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8506802821806425, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5446634786458878, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.16868976607170233, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1480969922484625, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0542574892951861, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.554055936498174, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8057647532879071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.919006272141284, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9956861395365123, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6492575126456515, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6383242501897703, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.021698821205388574, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09375771478007301, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14440624749042696, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.18901147358214543, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9164796974355581, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5610434840873499, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4090631408407686, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.353402311012041, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5420938471448138, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.215126489257173, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5446634786458878, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3760060396499641, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1480969922484625, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.34759946385433027, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7939626891336807, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7308339736497553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.209968407870803, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.324509310999541, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.014348341994299053, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6383242501897703, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2467449590955741, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09375771478007301, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14440624749042696, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.47055319406161433, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9164796974355581, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.923649710782423, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9159887047707682, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8092820583988328, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7488814699222777, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.459723343308567, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5446634786458878, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7595275972230895, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.906552597432788, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0542574892951861, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5327884046008624, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8307673972774936, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6324219812218941, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9055567436143752, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.014348341994299053, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3342064822635672, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5070592525826632, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09375771478007301, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.12037165843118004, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.27418234623615134, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9164796974355581, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.923649710782423, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9159887047707682, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8102891691678761, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.36335872110617845, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.336265679769741, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5446634786458878, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.44773564527924353, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1480969922484625, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0542574892951861, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9366237036806371, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8057647532879071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.209968407870803, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.324509310999541, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.014348341994299053, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6383242501897703, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.021698821205388574, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09375771478007301, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14440624749042696, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11094119683197601, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9164796974355581, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.923649710782423, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9159887047707682, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8092820583988328, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7488814699222777, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8506802821806425, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5446634786458878, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2017524033731134, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.064767816094128, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0542574892951861, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.47217976570291526, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8057647532879071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.209968407870803, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.324509310999541, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6492575126456515, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6383242501897703, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.10583148209334665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09375771478007301, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14440624749042696, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.27418234623615134, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9164796974355581, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0839638025028229, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7723301998218285, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0713624369371506, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5420938471448138, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8506802821806425, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5446634786458878, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9548423766136303, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.906552597432788, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5728579128283913, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4772489364811896, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8057647532879071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.209968407870803, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3810196137597783, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5949869254088039, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6383242501897703, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.21297327264430357, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09375771478007301, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.12037165843118004, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.18901147358214543, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6546053047788547, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.33557596996851075, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9159887047707682, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8092820583988328, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5420938471448138, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8506802821806425, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.798877025800365, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3760060396499641, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.23864608708167379, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0542574892951861, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9366237036806371, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8057647532879071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.209968407870803, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.324509310999541, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6492575126456515, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6383242501897703, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.021698821205388574, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07524706836998565, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.12037165843118004, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.18901147358214543, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6546053047788547, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1964320930350162, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5470967782812717, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8092820583988328, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5420938471448138, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8506802821806425, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5446634786458878, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7595275972230895, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.906552597432788, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8863587245876179, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7307800718812079, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8057647532879071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.209968407870803, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.324509310999541, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04720009434610879, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6383242501897703, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11005909303247566, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09375771478007301, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14440624749042696, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.27418234623615134, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9164796974355581, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.923649710782423, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9911869998761738, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8092820583988328, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7488814699222777, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8506802821806425, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6592829904299051, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7595275972230895, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.906552597432788, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0542574892951861, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4179443392422137, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.21995711422550623, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5402513071737503, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3415145028951577, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.18211096787572384, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9232594810375967, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.647189810411754, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07313863291212234, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.16395581230986545, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09712174185070865, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6795615373910593, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5401100975376836, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.492595626489514, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.698100354878744, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8988545766951549, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8724244721465573, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.32860035431178647, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.34055363199278144, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -5.165270727689536, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.05711254533206625, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4179443392422137, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.21995711422550623, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5402513071737503, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3617203733252623, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.18211096787572384, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9715265189993669, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.647189810411754, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07313863291212234, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.16395581230986545, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09712174185070865, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6795615373910593, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5401100975376836, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.295409793429722, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1611927477729982, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8988545766951549, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8093472901444511, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.32860035431178647, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4672824567075618, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -5.031900777537421, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.05711254533206625, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4179443392422137, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.21995711422550623, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7735011381565737, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.07670846561619443, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.18211096787572384, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9232594810375967, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.647189810411754, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07313863291212234, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.16395581230986545, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09712174185070865, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6795615373910593, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5401100975376836, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7117210187498544, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6971633789407831, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8988545766951549, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.07010343372797845, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.645191144800043, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5136272625747268, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -5.906990626889222, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6715502009501062, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4179443392422137, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.494674827506926, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.15948872868203, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.19223708667205064, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.18211096787572384, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9232594810375967, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.131886834568734, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07313863291212234, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.16395581230986545, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09712174185070865, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2526125583675647, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5401100975376836, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.039916268154946, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3274728983562456, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.564082177312482, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.114277709878503, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.32860035431178647, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4766457185129016, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -5.165270727689536, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0382768238336664, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2689062492604095, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.20634111932230254, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5402513071737503, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3415145028951577, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.18211096787572384, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9232594810375967, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.506071283566255, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07313863291212234, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.16395581230986545, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.32149583019532524, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.388760562813761, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5401100975376836, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.6098673209151766, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4908471275165439, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6248889625837666, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6734983573150521, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7224147223856052, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6145966134091325, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -5.696298238845991, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.05711254533206625, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4179443392422137, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.21995711422550623, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4171146002478765, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3415145028951577, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.18211096787572384, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9232594810375967, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.647189810411754, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07313863291212234, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.43233401763657997, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2543915737464415, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6795615373910593, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5401100975376836, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.513082849742873, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9931140138462917, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8507176073039813, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8093472901444511, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8828464274153139, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4439850114719539, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -5.696298238845991, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.01461464090809661, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4179443392422137, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8438867802689213, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1014191055762472, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3415145028951577, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.18211096787572384, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.282258921971206, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.698857314673165, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07313863291212234, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2072525420524126, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.32149583019532524, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.989000708417357, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5401100975376836, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.492595626489514, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.698100354878744, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4871485463229879, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8724244721465573, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.32860035431178647, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.05307110862536907, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -5.696298238845991, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.05711254533206625, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8730208835500601, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.21995711422550623, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7735011381565737, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3415145028951577, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.18211096787572384, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.675617238926733, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.647189810411754, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.04386157860737985, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.16395581230986545, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09712174185070865, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6795615373910593, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5401100975376836, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.492595626489514, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.39850264165083926, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8988545766951549, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8093472901444511, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.32860035431178647, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0638377129451303, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.484670793698556, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6715502009501062, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4179443392422137, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.21995711422550623, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7735011381565737, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.07670846561619443, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.18211096787572384, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3481366573534521, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.647189810411754, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07313863291212234, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.16395581230986545, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09712174185070865, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8377188669132263, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5401100975376836, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.492595626489514, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6971633789407831, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8962260660454439, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8093472901444511, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3653640581837828, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.34055363199278144, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.18808386184563064, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6715502009501062, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1690143742312955, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.21995711422550623, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1244065361364965, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2839400866317771, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.18211096787572384, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9232594810375967, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.647189810411754, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5033579379019967, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.16395581230986545, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20783223705067355, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6795615373910593, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5401100975376836, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.492595626489514, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.698100354878744, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6248889625837666, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8724244721465573, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.32860035431178647, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.147077686076947, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -5.696298238845991, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.05711254533206625, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.327786539315193, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.21995711422550623, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7735011381565737, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3415145028951577, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.18211096787572384, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9232594810375967, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.647189810411754, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.13065092841010006, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.16395581230986545, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09712174185070865, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6795615373910593, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5401100975376836, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.492595626489514, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5809886240410075, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8988545766951549, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8724244721465573, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.32860035431178647, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8697625535972133, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -5.165270727689536, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.05711254533206625, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4179443392422137, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.21995711422550623, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7735011381565737, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.07670846561619443, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.18211096787572384, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9232594810375967, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.647189810411754, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07313863291212234, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5349737043932956, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09712174185070865, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6795615373910593, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5401100975376836, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.492595626489514, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9031842582331417, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5495289364591698, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8093472901444511, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.35852695369798276, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6427249816546861, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -5.165270727689536, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6715502009501062, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0941943817092126, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.3862756535287204, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.45728980982087464, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.180414253827965, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2027910076783161, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7229001910882493, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.702287774011681, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.735850672924525, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3237379005871075, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.46343510526609943, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.111363369002149, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.441956201726998, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2925486144503873, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5270726099347726, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.8448101858229242, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.486672741675286, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.12848726684026013, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0326530107169292, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2739247747856108, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7787599649518747, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7907556785510238, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.3862756535287204, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5772896527082099, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.4585491896761322, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2027910076783161, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.715174987248484, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.159655761615342, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.137595192896935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9494259221071657, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.46343510526609943, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.111363369002149, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.441956201726998, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2925486144503873, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.47592597848311513, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6547998931272767, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.891202878362322, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.12848726684026013, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0326530107169292, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6081150160039966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2419589659796142, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0941943817092126, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.1674909404071485, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5772896527082099, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.180414253827965, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3577820278048518, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.167400696166434, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.159655761615342, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.735850672924525, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.560696700052119, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.395907849695748, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.111363369002149, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.441956201726998, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2925486144503873, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2961509646711145, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6547998931272767, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.891202878362322, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.12848726684026013, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0326530107169292, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2739247747856108, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7787599649518747, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0941943817092126, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.3862756535287204, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4307845285464262, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.180414253827965, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0554481367701865, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.167400696166434, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.159655761615342, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.735850672924525, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1450132227381824, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.46343510526609943, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.111363369002149, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.441956201726998, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.1283511806433393, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2961509646711145, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.1203167991699736, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.891202878362322, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.12848726684026013, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0326530107169292, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2739247747856108, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7787599649518747, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5048289492683827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.316754909045767, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5772896527082099, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.882678637292026, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2027910076783161, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.167400696166434, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.373547078153184, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.735850672924525, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3237379005871075, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.46343510526609943, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.111363369002149, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.441956201726998, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.714464312674207, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2961509646711145, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6547998931272767, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.891202878362322, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8799971936752685, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8697522670848553, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5192849359750746, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.49234713122378737, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6107524757007721, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.559881789221349, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2778626191612761, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.7408182874743843, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.078531085358529, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.32981094763822205, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.784821543168344, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6118299180448985, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.6577939794042695, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.949548089987178, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9731183516406032, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.2860887183562397, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9850355942142357, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6482443029248336, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8079572503058308, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.013050207205652864, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.48068747628755715, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11085417029652084, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.300522878262935, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.49642081349750794, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5452226459504366, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.345885994728712, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.730449051678979, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.837087144608503, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4163494198983644, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.18130091149489308, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.052698527588237, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4298661349053776, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.464727613278312, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7997367879307624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7328948341807164, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.2860887183562397, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8758452481739678, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3971745938496389, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6264759725002331, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.19746672624730946, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3221146200879732, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11085417029652084, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.992015359434993, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.06871211761466656, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5151441451532717, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.014774406418843, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.16387506200517643, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.837087144608503, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8000492133651833, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.32981094763822205, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.869234150735392, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2986998902778946, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.733910229500249, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5107118962601859, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9731183516406032, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.2860887183562397, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0305757383768395, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.436205334765844, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8079572503058308, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.013050207205652864, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6669275907146627, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.03418293768999736, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.300522878262935, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7210221434904543, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5870407580854895, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.559881789221349, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2778626191612761, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.1817381010931864, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.078531085358529, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.32981094763822205, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.784821543168344, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5155673706509798, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.6577939794042695, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.949548089987178, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9731183516406032, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.2860887183562397, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9850355942142357, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.30606273701878106, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8079572503058308, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9051850283422836, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.36598564018136925, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11085417029652084, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.7907921305139283, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.49642081349750794, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.43736781867650043, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.559881789221349, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.28601620240263853, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2631531180941202, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8000492133651833, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.13245708437639414, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7948421696174455, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2986998902778946, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9964507289102926, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5107118962601859, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9731183516406032, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.2860887183562397, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0305757383768395, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.213110201553728, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8079572503058308, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.013050207205652864, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.48068747628755715, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5889009414124537, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.300522878262935, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3987190257427821, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5452226459504366, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.956333584058802, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.602498719342915, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2547418795641656, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8000492133651833, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14755246442088837, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.566367730782937, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5668224586524422, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9964507289102926, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5857984559925603, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7328948341807164, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.2860887183562397, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6498341106568775, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8453222630001177, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8079572503058308, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.19746672624730946, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.054749244746694514, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.17276950233828647, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.992015359434993, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.03674913575763239, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4221469395986948, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.956333584058802, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.602498719342915, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2547418795641656, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8000492133651833, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.32981094763822205, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.566367730782937, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2986998902778946, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9964507289102926, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5107118962601859, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9731183516406032, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.2860887183562397, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0305757383768395, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8453222630001177, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7181766678008281, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.013050207205652864, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6669275907146627, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8737823115901656, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.03970883974204309, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.03674913575763239, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6107524757007721, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.877420680002472, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7267968551995863, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8862202094183539, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1236807911185178, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2116924540356699, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.052698527588237, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4298661349053776, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.464727613278312, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.949548089987178, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6365208585498953, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.871638024066005, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9850355942142357, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5919685758218175, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8079572503058308, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.013050207205652864, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.36493664304142837, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11085417029652084, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.992015359434993, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.509298749531615, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4221469395986948, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.877420680002472, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7267968551995863, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.837087144608503, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2264032647631167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2116924540356699, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.566367730782937, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9203314457774988, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9964507289102926, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7329046755039084, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7328948341807164, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.0555650711776745, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.055071915423628, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.23896257755396377, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9451061740974069, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.013050207205652864, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.998072804316485, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.12473674120573497, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.992015359434993, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.06871211761466656, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.018737106380952218, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.486597108771272, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5764496147912794, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.837087144608503, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9855686072727001, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6197899259669932, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.7120377045449446, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1248920056366638, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.6577939794042695, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8354325633162959, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.038502030301092116, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.18657059094889464, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8758452481739678, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9056193878525525, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8079572503058308, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.013050207205652864, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.28134710009957486, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2823667006845729, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.992015359434993, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.06871211761466656, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.30387776865730265, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.559881789221349, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0241860276856256, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.837087144608503, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9855686072727001, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6197899259669932, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5267055438050998, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1248920056366638, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.0693877859152305, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8354325633162959, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.37914290911667603, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.007875317227572, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5947604874226609, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6096930691970579, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8079572503058308, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.013050207205652864, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6339468869787788, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5795346196167233, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.976648504723673, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.06871211761466656, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.15299999633056677, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.559881789221349, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4053154748444414, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.837087144608503, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9855686072727001, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6197899259669932, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.052698527588237, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9520391400781291, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.6577939794042695, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8354325633162959, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5838923888193691, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8116378976781222, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8758452481739678, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9056193878525525, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8079572503058308, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.0442572279644409, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.28134710009957486, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2823667006845729, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.471485832533879, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.06871211761466656, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.15299999633056677, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.953816831996608, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5764496147912794, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.837087144608503, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8782331772057986, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.21067625571275816, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.052698527588237, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1248920056366638, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.6577939794042695, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8354325633162959, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.038502030301092116, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.10187775227896892, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8758452481739678, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9056193878525525, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8079572503058308, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.013050207205652864, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1985121659363718, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2823667006845729, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.992015359434993, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.19030976468514765, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.15299999633056677, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.770393231931253, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1636748761185682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.837087144608503, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9855686072727001, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6197899259669932, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.016307378079268, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1248920056366638, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.6577939794042695, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.34940441451109144, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.038502030301092116, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.04688825682607711, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8758452481739678, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9056193878525525, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6276563887732574, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.013050207205652864, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.28134710009957486, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2823667006845729, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.992015359434993, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.061559968372693404, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.15299999633056677, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.408243176622971, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5285105648564035, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.837087144608503, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9855686072727001, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6197899259669932, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.052698527588237, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9286993160131198, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.6577939794042695, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8354325633162959, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1813771733077087, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.04688825682607711, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.2219121238466895, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9056193878525525, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8079572503058308, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8189877500752696, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4409387812844898, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2823667006845729, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.992015359434993, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.06871211761466656, enabled: true}
species:
  - id: 78
    best_fitness: 10
    last_improved: 83
    created: 60
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015]
    representative:
      id: 9902
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.8760320170594058, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.26661234236530795, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.9671215942541965, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 3.072023721877192, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.8574256156279689, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.045537762372025836, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 2.8962376272650645, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.5642289886755265, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.252860311264931, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.9335316703872143, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.4103673714398948, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.07213615996764444, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.9800251657367156, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.10379434393690982, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.3008393875370585, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.6738077656459927, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.7936676248961685, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.4773947939888388, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -3.6925571298795328, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.2139183500780695, enabled: true}
  - id: 94
    best_fitness: 10
    last_improved: 94
    created: 70
    members: [10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024]
    representative:
      id: 9912
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.24709731816011882, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.7322083038247886, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.2503162055796753, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 3.88776689595667, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.43105220496832597, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.8638980615595816, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.22938355534944588, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.2999168700389687, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.412329390701819, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.2395839527399033, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -2.981782978986888, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -3.0468195065864925, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.2863057909446414, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.03763991432354874, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.7923746811847283, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.29549718942640946, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.019704721520033393, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.9361252880973454, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -4.451039047193845, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.28938134092184126, enabled: true}
  - id: 104
    best_fitness: 9.7254160495528
    last_improved: 90
    created: 74
    members: [10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034]
    representative:
      id: 9924
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.2780093944607719, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.9341513300548961, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.7225644387709641, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.8256879163223221, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.45624695047787456, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.2103405805928117, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 2.1376977238145587, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.12231068749107972, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.7690418073731047, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.298249201165993, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.29395790953271184, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.8065070537928416, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.24829488846242428, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.9280104563730758, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.6448846852400139, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.587267775792696, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.0364443672108345, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.6870319675363212, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -5.734133622632312, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.25146907376635697, enabled: true}
  - id: 112
    best_fitness: 8.375803246125079
    last_improved: 95
    created: 77
    members: [10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050]
    representative:
      id: 9934
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.042580283238938, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 4.914956841625623, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.842899727188709, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 3.8743176627818148, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.5205083956478105, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.8900599850599072, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 4.649800725780357, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.27678557817153426, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.637773681970609, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.3344340131251595, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.3296706698343073, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.009720169841746618, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.5675353863796264, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.4363634457438036, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.3313025866166384, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.8149331768397635, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.725217579781795, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.46233574022485596, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.9938364161677373, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.9990520698814415, enabled: true}
  - id: 115
    best_fitness: 9.586304616498529
    last_improved: 96
    created: 78
    members: [10051, 10052, 10053]
    representative:
      id: 9938
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.16152262588090338, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.7158683361522526, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.1688202786545587, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.20461607822506012, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.6002851957224267, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.28301601160333695, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.12167108626865852, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.04901881869852362, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.8557922480068758, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.7880554633820256, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.18468749796848138, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.6765453968102009, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.3198906956982477, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.11344653556107506, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.5871941459658339, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.5602437168729695, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.2379293412493662, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.3502342390561217, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 3.011433444490771, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.756747948070624, enabled: true}
  - id: 122
    best_fitness: 10
    last_improved: 94
    created: 81
    members: [10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067]
    representative:
      id: 9955
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.1032286734698717, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.8057647532879071, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.3507595300102446, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.9529300168998036, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.742167540389965, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.047033447475977, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.3724684197222753, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.09375771478007301, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.14440624749042696, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.27418234623615134, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.9164796974355581, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.7096015007397933, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.5007701227356931, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.06140905178918454, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.7488814699222777, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 2.8506802821806425, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.572860066024792, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.7595275972230895, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -3.739091190616761, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.0542574892951861, enabled: true}
  - id: 131
    best_fitness: 10
    last_improved: 93
    created: 84
    members: [10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079]
    representative:
      id: 9967
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.443074272932173, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.21995711422550623, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.6906125697040587, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.3415145028951577, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.45929742830834286, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.5819767258458528, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 4.174636431475515, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.09295345440993102, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.42869642734026014, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.12518732100561172, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.1663178892909434, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.1873804269161059, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 2.3223175797221236, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.698100354878744, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.8988545766951549, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.8724244721465573, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.32860035431178647, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.34055363199278144, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -5.165270727689536, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.8550157792232036, enabled: true}
  - id: 137
    best_fitness: 7.049052555528636
    last_improved: 95
    created: 90
    members: [10080, 10081, 10082, 10083, 10084]
    representative:
      id: 9980
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.0941943817092126, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.3862756535287204, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.5772896527082099, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 3.733325510799184, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.6256994058325684, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.3523277548519556, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 3.5600607177223544, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.06734893202711123, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.7844725762979243, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.46343510526609943, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -2.111363369002149, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -2.441956201726998, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.2925486144503873, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.2961509646711145, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.6547998931272767, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.891202878362322, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.12848726684026013, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.0326530107169292, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.6116609861079152, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.7787599649518747, enabled: true}
  - id: 139
    best_fitness: 9.28054133972944
    last_improved: 98
    created: 94
    members: [10085, 10088, 10090, 10091]
    representative:
      id: 9984
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.3824958284061426, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 4.559881789221349, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.5764496147912794, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 3.7408182874743843, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.251504596395203, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.0056126825929939, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 4.527664555668966, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.0348684458359954, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.266995930315606, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.7997367879307624, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.9731183516406032, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -3.2860887183562397, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.586203162541114, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.6046966984773082, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.8079572503058308, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.8766250871050956, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.13433881395343372, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.11085417029652084, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.955414152823494, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.33406928211538034, enabled: true}
  - id: 150
    best_fitness: 4.027218524629462
    last_improved: 99
    created: 99
    members: [10086, 10092, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9991
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.15299999633056677, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 4.559881789221349, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.5764496147912794, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.837087144608503, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.9855686072727001, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.6197899259669932, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 4.052698527588237, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.1248920056366638, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.6577939794042695, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.8354325633162959, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.038502030301092116, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.04688825682607711, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.8758452481739678, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.9056193878525525, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.8079572503058308, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.013050207205652864, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.28134710009957486, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.2823667006845729, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -3.992015359434993, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.06871211761466656, enabled: true}
  - id: 151
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10087, 10089, 10093]
    representative:
      id: 10087
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.5151441451532717, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 4.014774406418843, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.16387506200517643, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.837087144608503, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.8000492133651833, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.32981094763822205, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 4.869234150735392, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.2986998902778946, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.733910229500249, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.5107118962601859, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.9731183516406032, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -3.2860887183562397, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.0305757383768395, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.436205334765844, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.8079572503058308, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.013050207205652864, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.6669275907146627, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.03418293768999736, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -4.300522878262935, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.7210221434904543, enabled: true}
champion:
  fitness: 10
  generation: 2
  genome:
    id: 207
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.10861318014205762, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04214639765314265, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.014872586339904625, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2830136361723494, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3044792940688892, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4753625895163478, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.18052063057055082, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1675231276870208, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6632711227245187, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7413158530495207, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.04151178502801345, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3757605028741347, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7529938828569109, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.13280074346489634, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6910483199238509, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8430222255064799, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6679869332692321, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04070796869548815, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2429884727184498, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.837006191081479, enabled: true}
history:
  - [0, 0.5645262355201356, 0.006266680610695158, 0.056385116564077326, 0, 34, 2, 6, 20, 0]
  - [1, 5.133223823779815, 0.11558941206357189, 0.6280955363801287, 0, 130, 3, 6, 20, 0]
  - [2, 10, 0.3269147167986079, 1.3493007179578052, 0, 207, 7, 6, 20, 0]
  - [3, 10, 0.8979954590231694, 2.1197124357698374, 0, 300, 11, 6, 20.01, 0.01]
  - [4, 10, 1.7742579155448754, 3.0436532075488105, 0, 408, 9, 6, 20.01, 0.01]
  - [5, 10, 1.6609835396737187, 2.8565006188223556, 0, 526, 6, 6, 20.05, 0.05]
  - [6, 10, 1.3230731495864894, 2.5520310608031864, 0, 600, 6, 6, 20, 0]
  - [7, 10, 1.4632425203422292, 2.863395375241342, 0, 700, 5, 6, 20, 0]
  - [8, 10, 1.2523483471376349, 2.5143550538811823, 0, 800, 5, 6, 20, 0]
  - [9, 10, 1.2775603590145443, 2.431367222548535, 0, 923, 7, 6, 20.01, 0.01]
  - [10, 10, 1.9074323983275179, 2.960340226562414, 0, 1046, 9, 6, 20, 0]
  - [11, 10, 1.493233940766551, 2.5407081299517236, 0, 1100, 10, 6, 20, 0]
  - [12, 10, 2.263357131911286, 2.7181025210336007, 0, 1225, 8, 6, 20, 0]
  - [13, 10, 1.8949589435107408, 2.662011008867187, 0, 1300, 7, 6, 20, 0]
  - [14, 10, 1.660551107666773, 2.3814119886955907, 0, 1403, 6, 6, 20, 0]
  - [15, 10, 1.2777378336900376, 2.238035602690275, 0, 1520, 7, 6, 20, 0]
  - [16, 10, 1.4947988349604093, 2.534546334334323, 0, 1600, 6, 6, 20, 0]
  - [17, 10, 1.38486582647722, 2.470981476076643, 0, 1712, 7, 6, 20, 0]
  - [18, 10, 1.143268978912082, 2.181979257553349, 0, 1800, 7, 6, 20, 0]
  - [19, 10, 1.5976343154604122, 2.563061028719312, 0, 1900, 7, 6, 20, 0]
  - [20, 10, 1.7526823650797445, 2.6727890791346223, 0, 2000, 6, 6, 20, 0]
  - [21, 10, 1.8246272283635347, 2.723304578264934, 0, 2100, 7, 6, 20, 0]
  - [22, 10, 1.9777689236567502, 2.7567006398190377, 0, 2222, 7, 6, 20, 0]
  - [23, 10, 1.7323394380552626, 2.566747718836303, 0, 2315, 8, 6, 20, 0]
  - [24, 10, 1.6165961826323783, 2.5633690369041617, 0, 2400, 6, 6, 20.01, 0.01]
  - [25, 10, 1.3576489740194984, 2.3024789189258055, 0, 2500, 7, 6, 20.03, 0.05]
  - [26, 10, 2.076613078711867, 2.8086818277372405, 0, 2600, 5, 6, 20.02, 0.05]
  - [27, 10, 1.826519218810823, 2.4041063510303875, 0, 2700, 7, 6, 19.97, 0.04]
  - [28, 10, 1.3793921841275423, 2.381562957503389, 0, 2800, 6, 6, 19.92, 0]
  - [29, 10, 1.6591129420619868, 2.5469576898794997, 0, 2900, 7, 6, 19.94, 0]
  - [30, 10, 1.6217795934130677, 2.581584972065965, 0, 3000, 4, 6, 20, 0]
  - [31, 10, 1.8231866861504906, 2.650510934720371, 0, 3100, 5, 6, 20, 0]
  - [32, 10, 1.972822991737226, 2.6195149254637955, 0, 3200, 6, 6, 20, 0]
  - [33, 10, 2.003365281899205, 2.746329021228586, 0, 3300, 9, 6, 20, 0]
  - [34, 10, 1.8524107116289463, 2.924502490742004, 0, 3400, 7, 6, 20, 0]
  - [35, 10, 1.5856964956195645, 2.4503023821977643, 0, 3500, 7, 6, 20, 0]
  - [36, 10, 1.7254639493011874, 2.522157609221088, 0, 3600, 5, 6, 20, 0]
  - [37, 10, 1.5911722850672485, 2.437541192997184, 0, 3700, 5, 6, 20, 0]
  - [38, 10, 1.5654491324167419, 2.72427334998134, 0, 3800, 8, 6, 20, 0]
  - [39, 10, 1.8867032368011343, 2.761868063779012, 0, 3900, 7, 6, 20, 0]
  - [40, 10, 1.6339095641508878, 2.6525525009189885, 0, 4000, 10, 6, 20, 0]
  - [41, 10, 1.9991064439725468, 2.6625940189299024, 0, 4100, 7, 6, 20, 0]
  - [42, 10, 1.757673731852043, 2.565430993404551, 0, 4200, 7, 6, 20, 0]
  - [43, 10, 1.8350905082610618, 2.8581449654314413, 0, 4300, 7, 6, 20, 0]
  - [44, 10, 1.9499609725227969, 2.9280831150702102, 0, 4400, 8, 6, 20, 0]
  - [45, 10, 1.9672492170678788, 3.183390123885951, 0, 4500, 7, 6, 20.01, 0.01]
  - [46, 10, 2.0299023090982202, 3.117030356200408, 0, 4634, 8, 6, 20, 0]
  - [47, 10, 1.5948568230257203, 2.8871871466720345, 0, 4700, 7, 6, 20, 0]
  - [48, 10, 1.7292611768703723, 2.56048020731897, 0, 4800, 6, 6, 20, 0]
  - [49, 10, 1.8557164370771622, 3.013702236871705, 0, 4900, 8, 6, 20, 0]
  - [50, 10, 1.858571897405522, 3.173736289356614, 0, 5000, 8, 6, 20, 0]
  - [51, 10, 2.1869695085897143, 3.106811629283596, 0, 5100, 10, 6, 20, 0]
  - [52, 10, 2.0279122000762526, 2.9322436642677236, 0, 5200, 10, 6, 20, 0]
  - [53, 10, 1.8741972618714362, 2.7766710015854743, 0, 5300, 7, 6, 20, 0]
  - [54, 10, 1.9820021241440633, 2.9210657722294036, 0, 5400, 9, 6, 20, 0]
  - [55, 10, 1.6562063100418742, 2.89439269025949, 0, 5500, 7, 6, 20, 0]
  - [56, 10, 1.624193834393659, 2.608127767383247, 0, 5600, 8, 6, 20, 0]
  - [57, 10, 2.2027992007864152, 2.8319849923236813, 0, 5700, 8, 6, 20, 0]
  - [58, 10, 1.6125570253421466, 2.5613886303363427, 0, 5800, 8, 6, 20, 0]
  - [59, 10, 1.8352757296644, 2.704045991141935, 0, 5900, 8, 6, 20, 0]
  - [60, 10, 1.6366874565770972, 2.5030900778288108, 0, 6000, 9, 6, 20, 0]
  - [61, 10, 1.6985734721187544, 2.4836245380692508, 0, 6100, 6, 6, 20, 0]
  - [62, 10, 1.382030633229302, 2.205746218938889, 0, 6200, 7, 6, 20, 0]
  - [63, 10, 1.535202765778495, 2.4942948039256976, 0, 6300, 7, 6, 20, 0]
  - [64, 10, 2.083703062812771, 2.683332567946415, 0, 6400, 6, 6, 20, 0]
  - [65, 10, 1.7192617770533294, 2.7573402222341126, 0, 6500, 8, 6, 20, 0]
  - [66, 10, 1.8252756447032175, 2.7543210454315976, 0, 6600, 8, 6, 20, 0]
  - [67, 10, 1.9619188270571917, 2.9056342589642608, 0, 6700, 7, 6, 20, 0]
  - [68, 10, 1.9851253498069412, 2.91084945483227, 0, 6800, 9, 6, 20, 0]
  - [69, 10, 2.110706444598885, 2.9737707449888218, 0, 6900, 7, 6, 20, 0]
  - [70, 10, 1.857247211329061, 2.4566116884202795, 0, 7000, 10, 6, 20, 0]
  - [71, 10, 1.9170626495968006, 2.544777143071662, 0, 7100, 8, 6, 20, 0]
  - [72, 10, 1.810692413151217, 2.5636340935052693, 0, 7200, 9, 6, 20, 0]
  - [73, 10, 1.6030100565082381, 2.6048247793517683, 0, 7300, 11, 6, 20, 0]
  - [74, 10, 1.8588366690522238, 2.786371721904908, 0, 7400, 12, 6, 20, 0]
  - [75, 10, 1.8122993333257267, 2.666671550564704, 0, 7500, 14, 6, 20, 0]
  - [76, 10, 2.1020270468496562, 2.859802421110396, 0, 7600, 13, 6, 20, 0]
  - [77, 10, 2.0829986014097117, 2.7093966573288384, 0, 7700, 14, 6, 20, 0]
  - [78, 10, 1.8472983889126238, 2.985073474059461, 0, 7800, 14, 6, 20, 0]
  - [79, 10, 1.9852436139217398, 2.599786728544362, 0, 7900, 15, 6, 20, 0]
  - [80, 10, 1.7518875294194034, 2.668711225083554, 0, 8000, 15, 6, 20, 0]
  - [81, 10, 1.8456117312202827, 2.837684535725956, 0, 8100, 15, 6, 20, 0]
  - [82, 10, 1.6606504588281215, 2.861074983509857, 0, 8200, 14, 6, 20, 0]
  - [83, 10, 1.7124477974518688, 2.8141591800585677, 0, 8300, 14, 6, 20, 0]
  - [84, 10, 1.888672984122738, 2.7332083517945702, 0, 8400, 13, 6, 20, 0]
  - [85, 10, 1.2664022121602916, 2.6843245873808677, 0, 8500, 13, 6, 20, 0]
  - [86, 10, 1.9703146934840143, 3.0901349778807963, 0, 8600, 11, 6, 20, 0]
  - [87, 10, 1.8833079610552028, 2.683282963728804, 0, 8700, 11, 6, 20, 0]
  - [88, 10, 1.9980912255238175, 2.8118903447001196, 0, 8800, 12, 6, 20, 0]
  - [89, 10, 1.8832646826267763, 2.710909577148146, 0, 8900, 11, 6, 20, 0]
  - [90, 10, 2.0020492222462924, 3.072888687166927, 0, 9000, 12, 6, 20, 0]
  - [91, 10, 2.071206369314318, 2.8585780862877765, 0, 9100, 11, 6, 20, 0]
  - [92, 10, 1.9108962310608488, 2.8403807137478636, 0, 9213, 10, 6, 20, 0]
  - [93, 10, 2.1160064355492083, 2.734202020307598, 0, 9300, 10, 6, 20, 0]
  - [94, 10, 2.295171026459466, 3.3030169133130394, 0, 9400, 12, 6, 20, 0]
  - [95, 10, 2.3046997793008, 2.8789453712879323, 0, 9500, 12, 6, 20, 0]
  - [96, 10, 1.8381230973848122, 2.8471083357892804, 0, 9600, 14, 6, 20, 0]
  - [97, 10, 2.0408198759975966, 2.871056519461399, 0, 9700, 13, 6, 20, 0]
  - [98, 10, 2.103011655455974, 3.148458979518264, 0, 9800, 11, 6, 20, 0]
  - [99, 10, 2.007831557381516, 3.319423164002646, 0, 9900, 12, 6, 20, 0]
# checksum fnv1a64 ed36dc87ab467f00
