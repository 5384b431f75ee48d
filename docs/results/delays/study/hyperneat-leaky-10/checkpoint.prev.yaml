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

rng: 9145232837256699044 11936721963534230515 679716866600025674 902857018908979203 10885214862226733584 9840358169222720055 16723022314163297647 10780484999415475823 9621157186813969990 11228495389292631004 5643487375052503126 4509175887186863639 16920757919637349175 5105884112513422788 17880903394207749311 12205169252912598782 9517044552673786647 7776767812546227450 3360221987620272848 2119689066976966061 649893665696718843 18413461726007250051 3886974389968859638 13836997226095260362 2705310658743574051 15572791729840234432 688229788819204337 3922367556405515210 7376220722390381869 4245081311395884180 14063970471974630265 5853985817297634378 1737461650214434522 13903408681454088349 16553845487670701392 5116591236493820273 14418364776370365114 543125231745800173 13523549824446754549 962011656360773340 3567507525647590617 16879524264433112973 5494055665974807103 1156103389616017097 6178136160485818047 10643016408182597882 5883377073346444590 12743116165322591555 3585274433164219735 7265090731112897007 2111820626378177701 8199494666710951180 2720066334686553750 17187186976160103260 7609785808905815271 6715543803775364330 6876500761506333146 4951014086355581729 15611374352476788515 14458210099359528219 14217925262093163250 11535995723397213946 16048882106056805459 11695962346040764156 5196179954264143196 14845301518045534956 552851378542945121 14435777911975009528 3183573146129818249 258184858424412919 9737342524901071453 12927368919322597855 570067106485492819 8546352728896417607 3662006853996752364 2484053981320341409 16235956432224148711 8169135653283315971 5849887903550086950 9822547558358648942 13160123432851640211 13546824528169147838 3306869815092093161 11861470978483205701 10086020917998570930 11029069940774789417 8339687436360823442 13460472877134821058 8504415102347567528 15592975690271378608 7624349628777963323 16752997242308366620 15284080679630503633 18193991054316771529 13161050665099028997 3731643540830361934 12652644998333647618 587107814557507714 4887021430307627966 13899402208838517978 4034299664543519153 6151039252819703227 5248761071620510659 713823585114827857 11702547404653164265 12487080270616605788 8260508093021201309 1261255828392830043 5431113193058987759 12118007906676523107 9942328083061123487 13903503486701793918 9154235552846543625 15468681700309723288 10993391064363923916 7538316592615778856 8097006909518085432 8786060849614459627 2569670823163771633 16579396367741519270 5895041131246496806 172564439556648646 14535016669858382806 2624907157960334180 3155820393001895008 2271655845972121033 16290311569820850920 5480202947642019309 1216457373903545530 3111370684491598003 2136287251069442996 1577602566037064127 4392720239351345077 12578491660189972339 1329512829071332838 15404757166690170400 4300303407687217644 6965984328887633811 17880411463863958258 5518551013619087067 11667112796725471373 8760856094040762741 3249866608004873738 6388043140946097254 7850068108541599324 12407017242931278490 12030842384078355269 11536463044978347486 4683349506229270050 14550250899756046034 17346417612651988290 7222941028785952239 17906715012938584167 11568947090511524044 333357684566410457 8061401458790285923 17816388612911593270 299075559485477212 11257327651147085999 3097735638285960852 821921789455184784 15447012430198567099 12485216993879338760 15030534745053902222 3100252873695130008 4897290174448640393 9344654532720977790 18320538669538087297 7183285806971231026 13661827870648797556 8632646383515525285 12084630513308673183 8482515947930777840 6896986654598924805 9051874208077865162 15163219328801936736 15621363583188062241 1892165462599760087 2455129752534789492 3866910575713466332 7872764424796337114 11374027239754652306 4694895997441199208 5611610830969637668 11838207440924894609 12645794783026838354 10359325206538433251 17151163909595325256 16768195009425023642 14357228620330567778 14822738277679764603 4386770616566920903 17867300042813917855 9562669658081127599 17038356484971016404 18191441871238040418 13767692149568453669 8621334405572257833 4124504962502780778 5870016206369777341 14601685638256407993 9539934069445823903 8045126014765478131 5468846011785334877 11439598975723529842 12374170441685439235 1453697946387481232 14323874816001157921 3610138689060095598 4218935470715491074 16216586392352862216 17710738848155753746 18092295608575315813 17103503195569516605 10122346216860942597 11377960407946582397 11206426781369467718 17297245348814264687 7762621373310575471 1810768280173823697 13713519070238947022 6580776100284908641 14935936131201019347 18059618733734023148 12955860315616072614 1233043628198759924 14430292752313685238 14092425286171261330 5868796200231492049 2097345228377859375 8021524031806170861 12855154609803438574 10573262327023886492 10762056481925584837 1246098829794901724 2255475402500497874 7368683606367535811 2367391258321339448 17858336432313989297 12419059302789851825 13882175411013818867 6938976598758932527 4111517434857610298 4728554708240765234 11759429371712434502 18198530855204875225 13548499549898156166 17553925994372518959 12430056609577648857 17743700593040724887 424356564806153901 11264621670763244850 6605553868487005396 137415490841159796 16581260648458530356 16577961351985969473 11843193770151027669 605838239957860728 377861217076135255 7955227198925831766 14276820966523946336 14254395108264718875 2232313420098384630 11686777312218474779 1217199194757299758 8436941842128824888 11194143663976152403 3545658880892071075 3549842027345069657 4222584082188467688 9794631462798169493 14385161583090977120 493783059118477062 11557319722670284727 3130952498481297844 12920442288357310430 4439526413043237582 5916042726181645593 16360841550536734001 10265127046920032301 15890668920355756722 1577678874995054094 16274946680287790077 12843320495512433950 9146186106347919285 12922211390484344100 1637918720341141373 4352702450195057959 12475105781627849628 12347380213665448495 8401253188061620973 12065485300124501943 10576157099803670709 3978656475473401145 5823099884439687176 6164884493688704004 4010197339730809317 18295958688402617432 690044131069228948 469399157262065094 2230636580752856198 3100722449502235854 13539185348975779188 14516603001312052925 14632599544438917247 16893694459531530957 7522137596326548330 2673638130669645694 3626073701917856027 16541995212142150014 16659822360900578331 5026694611242118193 212
next_genome_id: 10000
next_species_id: 22
threshold: 6
innovations:
  next_node: 9
  next_innovation: 14
  connections: [[0, 5, 0], [0, 6, 5], [1, 5, 1], [1, 6, 6], [2, 5, 2], [2, 6, 7], [3, 5, 3], [3, 6, 8], [3, 7, 10], [3, 8, 12], [4, 5, 4], [4, 6, 9], [7, 5, 11], [8, 6, 13]]
  splits: [[3, 5, 7], [3, 6, 8]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.995373888237738, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2117195251942725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.784210238338894, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2996128093494124, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4564422763155916, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.016574448004673, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 7.673938154058175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5258562371721875, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.483376458248827, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9950167726414382, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.995373888237738, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2117195251942725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.784210238338894, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.147745309714642, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7338554672973645, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3289330303584703, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 7.333361554052992, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.589694705628132, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.043630116012681, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9950167726414382, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7746970626296639, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0218530613208814, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3731506927555046, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7095514824557265, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07660220857860789, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0166383535529344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2252267567960522, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3309432289230704, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.596464036879598, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4613892566058637, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9192758719076213, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0218530613208814, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.784210238338894, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.858949952185818, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7464354509009041, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.016574448004673, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 7.237326291944239, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7982338107155487, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.77089885900834, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9950167726414382, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.7727096393399884, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2117195251942725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1783774455482159, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3585934552166288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.15870140219893175, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4602033346520114, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 8, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5258562371721875, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.596464036879598, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8443474633623456, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2915023997437034, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2117195251942725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.02561229281902533, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2996128093494124, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4564422763155916, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.173329900824738, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 8, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5258562371721875, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.483376458248827, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9950167726414382, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3906711167280843, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.268997618766417, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3607944108229892, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2996128093494124, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4617904692927426, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.016574448004673, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 7.444966330537792, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.589694705628132, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.483376458248827, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.090748120936139, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.510588899129556, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7073080416050561, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0154603028067022, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4620564678831212, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4564422763155916, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.53300036041224, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 8, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9647462817148297, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.043630116012681, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2033247341907822, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9742485593558596, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.084290627733459, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4921408818932373, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8326990920432622, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6698653191013199, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.31894600509950566, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 7.309841539986901, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2965325263206695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.909504077344017, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.191443283195974, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.504393340838487, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.084290627733459, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.252289750572595, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1103157777437893, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6698653191013199, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.4455865083921906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 7.237326291944239, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2107316354620234, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.113906500380276, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.191443283195974, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3906711167280843, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2117195251942725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0154603028067022, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9970674796315715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4564422763155916, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.016574448004673, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 8, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.589694705628132, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.338536814809529, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3134888201285988, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.995373888237738, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2117195251942725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.784210238338894, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6825603218459584, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6753233338333873, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0166383535529344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 7.673938154058175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5258562371721875, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.483376458248827, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.07988769367737092, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0712426996186073, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6545959581859575, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2020683776649552, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3585934552166288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6698653191013199, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0166383535529344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 8, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7369603047635995, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.596464036879598, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6785367900055566, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3906711167280843, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.126136559158214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1783774455482159, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2996128093494124, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.11363481468095415, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1098304722156733, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 7.7674065891248665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.31869432899338973, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 7.493429561639685, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.26740823056356, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.490713478184636, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2117195251942725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1783774455482159, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2631552301265143, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4564422763155916, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.016574448004673, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 8, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7815421205638109, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.19200245054224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9950167726414382, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3323411111894673, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.126136559158214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9106034227595072, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8326990920432622, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.13409991307470276, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0166383535529344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 7.444966330537792, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0384805888298982, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.527722449737146, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.090748120936139, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5192636039854408, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.593004580163863, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9359609157512133, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7095514824557265, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6698653191013199, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8693803539710574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 8, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.589694705628132, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.338536814809529, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2033247341907822, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.504393340838487, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.084290627733459, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3592825057574622, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2996128093494124, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3333916946563718, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.016574448004673, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 8, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.589694705628132, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.113906500380276, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6250337890168199, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3906711167280843, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7073080416050561, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3592825057574622, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2996128093494124, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4564422763155916, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.016574448004673, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 7.673938154058175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.589694705628132, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.043630116012681, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0315958717532914, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.453528007858386, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.126136559158214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3731506927555046, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2996128093494124, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6698653191013199, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0166383535529344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 8, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.236455588900236, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.596464036879598, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.191443283195974, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.730321620014, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.9048518836838406, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5426873675529726, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.357611906890863, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4564422763155916, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.016574448004673, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 7.673938154058175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5258562371721875, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.540220201145686, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9950167726414382, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.453528007858386, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3674190372146904, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3585991654486027, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3585934552166288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0844895077234429, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0166383535529344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 7.673938154058175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.589694705628132, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.043630116012681, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.191443283195974, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.453528007858386, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7073080416050561, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1111946502547732, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4620564678831212, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6698653191013199, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0166383535529344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 7.673938154058175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.589694705628132, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.371287737636794, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.191443283195974, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3906711167280843, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3792638877363017, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1111946502547732, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.42601015246742646, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6698653191013199, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5471349871858866, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.35101534371915855, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9647462817148297, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.567715024859407, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2033247341907822, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.17640542516706, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.126136559158214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7849428462518135, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9216868138278744, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.36705026004757413, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5328838072646933, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 7.444966330537792, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0384805888298982, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.892963940115823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1304483776748329, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.41340893201704165, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2117195251942725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3592825057574622, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2996128093494124, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20763958761793494, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.393233533865341, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 8, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6648864152129567, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.675036627979746, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8138503414122482, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.453528007858386, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.126136559158214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.808043410576914, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5692952508082292, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5582410732047143, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0166383535529344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 8, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7329035260231318, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.043630116012681, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9450766843949978, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2161280177303206, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2811696971124555, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5342980880525974, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2996128093494124, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08778841726349534, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9246400330680367, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 7.673938154058175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0384805888298982, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.326714328864725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4792756663816224, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.995373888237738, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2117195251942725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.784210238338894, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8377372739065896, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4564422763155916, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.016574448004673, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 7.835863242201614, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.236455588900236, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.364245921847539, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.191443283195974, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.490713478184636, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3060401443515937, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1783774455482159, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3585934552166288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5582410732047143, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1269255717157316, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 8, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1616933134298657, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.043630116012681, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.191443283195974, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.453528007858386, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.126136559158214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3731506927555046, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7130214282658033, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6698653191013199, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0166383535529344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 7.369218833560182, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12283181090585743, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.626621354085965, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1478024949481007, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.490713478184636, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.126136559158214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5342174638614199, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3585934552166288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6698653191013199, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0166383535529344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 8, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7369603047635995, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.761693609011993, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.191443283195974, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3906711167280843, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.762120913687222, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3731506927555046, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1840345769604672, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4564422763155916, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.016574448004673, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 8, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3440038706846975, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.031220016634905, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3936146929639486, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3906711167280843, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7073080416050561, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1783774455482159, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4620564678831212, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6698653191013199, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5471349871858866, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 8, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.589694705628132, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.596464036879598, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.191443283195974, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2161280177303206, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.126136559158214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9106034227595072, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.289317289838838, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4564422763155916, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2676726138528185, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 7.673938154058175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0384805888298982, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.8426983761924314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.46636524451010863, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7991693137676377, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.126136559158214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6843336616737179, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2996128093494124, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6698653191013199, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0166383535529344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 7.835863242201614, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7838878647790749, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 7.4343311089608015, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.191443283195974, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8758863611749377, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2117195251942725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3607944108229892, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6026612192437004, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.13409991307470276, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0166383535529344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 7.237326291944239, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.62834127318504, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.8828258306929255, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9996559896287234, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8758863611749377, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0218530613208814, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.35493310016121327, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7095514824557265, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07660220857860789, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0166383535529344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 7.237326291944239, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9647462817148297, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.571440617199752, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4613892566058637, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6530974876378333, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.23216044377397, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9819963699519364, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2996128093494124, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4564422763155916, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.016574448004673, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 7.673938154058175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.24944853780386134, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.483376458248827, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9950167726414382, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.253062729448954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.126136559158214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1783774455482159, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3585934552166288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6698653191013199, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0166383535529344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 7.765965439019618, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5258562371721875, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.483376458248827, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9950167726414382, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3906711167280843, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2117195251942725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3592825057574622, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2996128093494124, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4564422763155916, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.016574448004673, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 8, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.589694705628132, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.65724597967447, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3936146929639486, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.406621552936964, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0218530613208814, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3038343801545231, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7095514824557265, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07660220857860789, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0166383535529344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 7.237326291944239, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1397435755107217, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.571440617199752, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8255401625686277, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6530974876378333, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.126136559158214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.784210238338894, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3585934552166288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4564422763155916, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0166383535529344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 7.799760354407646, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5258562371721875, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.483376458248827, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2329004490746214, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2161280177303206, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.126136559158214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9106034227595072, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2996128093494124, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4564422763155916, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0166383535529344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 7.5773043909419115, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0384805888298982, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.326714328864725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9819471296385415, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.453528007858386, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6091642400260293, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3731506927555046, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2996128093494124, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6698653191013199, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0166383535529344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 8, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.236455588900236, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 7.422228220696868, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.191443283195974, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.453528007858386, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.126136559158214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2281518413117065, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3585934552166288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6698653191013199, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0166383535529344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 8, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1153702807441848, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.215236681867982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0345088768547033, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.37927281174150124, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.268997618766417, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3607944108229892, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8326990920432622, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.13409991307470276, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5471349871858866, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 7.444966330537792, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.589694705628132, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.892963940115823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7142253592701722, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.453528007858386, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.126136559158214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2328790831929948, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1828864864762325, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6698653191013199, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0166383535529344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 7.835863242201614, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.236455588900236, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.326714328864725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.191443283195974, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2402639665577901, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2117195251942725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1783774455482159, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3585934552166288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4564422763155916, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.016574448004673, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 8, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7369603047635995, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.596464036879598, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9950167726414382, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3906711167280843, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2117195251942725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3592825057574622, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6615032788605666, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4564422763155916, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.016574448004673, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 8, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.589694705628132, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.483376458248827, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3936146929639486, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.490713478184636, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.3224345187414595, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3592825057574622, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2996128093494124, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5864157880933379, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9696050987301583, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 8, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5756297193226365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.596464036879598, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.888541209349076, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6530974876378333, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2117195251942725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6857881689665345, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2996128093494124, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.46277472262248753, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8693803539710574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 7.673938154058175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5258562371721875, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.483376458248827, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9950167726414382, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6723725860596885, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2117195251942725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.784210238338894, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2996128093494124, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4564422763155916, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.688828192008275, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 7.427864191562025, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5258562371721875, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.483376458248827, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9950167726414382, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6683315315418021, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.273390952827101, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3592825057574622, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7270836361286671, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4564422763155916, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.6500133600040803, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 8, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1527787678143771, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.596464036879598, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.191443283195974, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3906711167280843, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0841946449295703, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1111946502547732, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2996128093494124, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.403154986495444, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.4220816060994075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 7.673938154058175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.589694705628132, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.483376458248827, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9950167726414382, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.56063323503807, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.084290627733459, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6633306261148104, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4407067284665753, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21524113061017364, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9096027544310288, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 7.237326291944239, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3189845143228718, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.311979894540872, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.020534330538015233, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.453528007858386, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.126136559158214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1111946502547732, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4620564678831212, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6698653191013199, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0470974089177574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 8, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.589694705628132, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.7780824605086964, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.191443283195974, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1382222069887182, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.268997618766417, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1783774455482159, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8326990920432622, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5255745943890273, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0166383535529344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 7.444966330537792, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.589694705628132, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.623129045389966, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5744552506503571, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.453528007858386, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.120056246030402, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.30088194936781126, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2996128093494124, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4564422763155916, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0953026724207824, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 8, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5258562371721875, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.907742250122031, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9950167726414382, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.504393340838487, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2117195251942725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3607944108229892, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8326990920432622, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3048464043758696, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.4455865083921906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 7.237326291944239, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2766240163281537, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.113906500380276, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9826629753968287, enabled: true}
  - id: 9960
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
      - {innovation: 0, source: 0, target: 5, weight: 1.2161280177303206, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.126136559158214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9106034227595072, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9195968676046629, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4564422763155916, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.6242230491812224, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 7.107894095936328, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.065532921970912, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.1385440664124475, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9950167726414382, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6590581772841009, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4501102452721955, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3152717485796144, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2996128093494124, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7795104590776952, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.016574448004673, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 7.673938154058175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5258562371721875, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.483376458248827, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9950167726414382, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.453528007858386, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2117195251942725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3607944108229892, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8326990920432622, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.13409991307470276, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0166383535529344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 7.444966330537792, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2965325263206695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.892963940115823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.191443283195974, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.510588899129556, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.593004580163863, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2463100390035873, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7095514824557265, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6698653191013199, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.27153544836642, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 8, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9647462817148297, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.338536814809529, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.2815441950460884, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2161280177303206, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.126136559158214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9106034227595072, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4620564678831212, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3627568322465648, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5413502923082576, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 7.673938154058175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0384805888298982, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.830134616202278, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9040815013286769, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.37927281174150124, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.82141949247151, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1254670517834637, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8326990920432622, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.13409991307470276, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.410181707101875, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 7.411322782753516, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2495327030906895, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.892963940115823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.191443283195974, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.453528007858386, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.126136559158214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6449966140945814, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8322346965033105, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1988271392899015, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0166383535529344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 8, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7369603047635995, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.215236681867982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.091337202288045, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.995373888237738, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.347742809725732, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.784210238338894, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2996128093494124, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4564422763155916, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.016574448004673, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 8, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5754238484022922, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.483376458248827, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9950167726414382, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.995373888237738, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.75050389158044, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8342781732972243, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2996128093494124, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4564422763155916, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8693803539710574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 8, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.589694705628132, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.043630116012681, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9950167726414382, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.453528007858386, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.126136559158214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9106034227595072, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2996128093494124, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4564422763155916, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8693803539710574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 7.12935566792199, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.589694705628132, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.043630116012681, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2639498080202938, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6246964938143795, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2117195251942725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3607944108229892, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8326990920432622, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3147248675602319, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.70435168881247, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 7.386278513566973, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2965325263206695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.892963940115823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.090748120936139, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.17659378308337637, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.126136559158214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9641730676334735, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2406049617870722, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6698653191013199, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0166383535529344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 8, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9647462817148297, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.571440617199752, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4613892566058637, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2884498842849321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6170393848952052, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1111946502547732, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4620564678831212, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4564422763155916, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5471349871858866, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 7.584770143036059, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.589694705628132, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.043630116012681, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9950167726414382, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2161280177303206, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9139186158737935, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.27419647034478833, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2004911176459157, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5582410732047143, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8693803539710574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 8, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0207679456421448, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.123605425547812, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9450766843949978, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8758863611749377, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.333773711224507, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.784210238338894, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7095514824557265, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4564422763155916, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.13443756592976075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 7.386161493795277, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5123664447594742, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.41854201731567153, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5842184389114213, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6530974876378333, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0218530613208814, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.784210238338894, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7095514824557265, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4564422763155916, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.016574448004673, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 6.728063925560529, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5810687724893042, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.483376458248827, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9950167726414382, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.331158568551876, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0249455127999583, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3731506927555046, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9088335540788063, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8597657920693571, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0166383535529344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 7.444966330537792, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.589694705628132, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.892963940115823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.090748120936139, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.453528007858386, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.126136559158214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3731506927555046, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0113836882074205, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6698653191013199, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0318074365013667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 7.835863242201614, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.649518664212408, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 7.077985926042117, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.191443283195974, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16707801622022475, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0141337515641167, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24993478814441128, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.738537429090126, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1529524320295981, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.660246247238123, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.188040378499052, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.007211596389618, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7929335305985916, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.21343974818258826, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4784701738441608, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.530785500710139, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3725409895310094, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6943715287253718, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5974933438943881, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.660246247238123, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8530913879346397, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1151280076007872, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3471982904556263, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.562203324796778, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16707801622022475, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3113508581813298, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.23560305463305387, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.738537429090126, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.28309658767544316, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.2336873695367143, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5414175982308158, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11729075949929008, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7929335305985916, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6591170998657201, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16707801622022475, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.530785500710139, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.34989335617308487, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6943715287253718, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7449441446477125, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.660246247238123, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8530913879346397, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0388248057928777, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4931119684717347, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3888300436294312, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.05876983786350598, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.530785500710139, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3725409895310094, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6943715287253718, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7449441446477125, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.660246247238123, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.979641030633923, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.24226876141949716, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.612144709069075, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.562203324796778, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16707801622022475, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6466977038144657, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.18573468362303353, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2921068617948401, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7449441446477125, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.660246247238123, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5414175982308158, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8359113520733044, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.612144709069075, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.21343974818258826, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16707801622022475, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0140455094604435, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.40701847437580335, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0398916628239978, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6622139607898183, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5820783395347267, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8603154664466388, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3564756233776682, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7929335305985916, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.37115664778172, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.48557473499281434, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3113508581813298, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.12546641883386916, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1781817529580811, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.42694556817972706, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5820783395347267, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8603154664466388, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2594650870436315, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.4510901904675144, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5069836819976652, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16707801622022475, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7284797323917924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.014206880530218013, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6466522026152464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.46343005657056, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5635356290752407, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9681834285448392, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.007211596389618, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4931119684717347, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.21343974818258826, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6540527046896671, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2056503684110167, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.014206880530218013, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.212411359559493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.46343005657056, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5635356290752407, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3201856043528637, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.007211596389618, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8316062434993043, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.21343974818258826, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4784701738441608, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3021051105436974, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3725409895310094, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6943715287253718, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7449441446477125, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.660246247238123, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.188040378499052, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.007211596389618, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.601265485202008, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.21343974818258826, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16707801622022475, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0677877812388135, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1799365746928085, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.738537429090126, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1529524320295981, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.660246247238123, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.188040378499052, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.46872210140865844, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1267869855782333, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5969186798545958, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4784701738441608, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0141337515641167, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.961841929955781, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0398916628239978, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6622139607898183, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.660246247238123, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8603154664466388, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.007211596389618, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1893895662347056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6465723657257572, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.26348452692518354, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0141337515641167, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5877213435763586, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2679158807999789, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1529524320295981, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.352740208528297, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3201856043528637, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.007211596389618, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7929335305985916, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9064465471115237, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16707801622022475, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0141337515641167, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24993478814441128, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.738537429090126, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1529524320295981, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.660246247238123, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.188040378499052, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.007211596389618, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.7174157565006727, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.21343974818258826, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7422730531878229, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5382257106104573, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.014206880530218013, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.869173752106867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.46343005657056, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5635356290752407, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8603154664466388, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2348691834068553, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.211072169902, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.37115664778172, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.38888623305060444, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6466977038144657, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6412611520529998, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.738537429090126, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.24426501686413865, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.660246247238123, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5414175982308158, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.38979670829701, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7929335305985916, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.21343974818258826, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.48557473499281434, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4777964183904664, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.12546641883386916, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.907148732076428, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9848862634883007, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4422043279763956, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8603154664466388, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4068312635187012, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.258645497385614, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.06284622841695364, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16707801622022475, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0141337515641167, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24993478814441128, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.00948040384268578, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1529524320295981, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.660246247238123, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.94571642235547, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.007211596389618, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7929335305985916, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.21343974818258826, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16707801622022475, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3113508581813298, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.12546641883386916, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.223657103780633, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.10809518966554704, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.630698387831609, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8603154664466388, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.38081857766993743, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7929335305985916, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.37115664778172, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16707801622022475, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.683842076435945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9088767400291807, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.738537429090126, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.46343005657056, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.660246247238123, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5297499709725701, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.007211596389618, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7929335305985916, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.21343974818258826, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.48557473499281434, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7747185255685997, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.12546641883386916, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1781817529580811, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.28309658767544316, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5820783395347267, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3201856043528637, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5720995889684304, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.258645497385614, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5969186798545958, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 13
    created: 0
    members: [9900, 9901, 9902, 9903, 9904, 9905, 9906, 9907, 9908, 9909, 9910, 9911, 9912, 9913, 9914, 9915, 9916, 9917, 9918, 9919, 9920, 9921, 9922, 9923, 9924, 9925, 9926, 9927, 9928, 9929, 9930, 9931, 9932, 9933, 9934, 9935, 9936, 9937, 9938, 9939, 9940, 9941, 9942, 9943, 9944, 9945, 9946, 9947, 9948, 9949, 9950, 9951, 9952, 9953, 9954, 9955, 9956, 9957, 9958, 9959, 9960, 9961, 9962, 9963, 9964, 9965, 9966, 9967, 9968, 9969, 9970, 9971, 9972, 9973, 9974, 9975, 9976, 9977]
    representative:
      id: 9800
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.995373888237738, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.2117195251942725, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.784210238338894, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.2996128093494124, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.4564422763155916, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.016574448004673, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 7.673938154058175, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.5258562371721875, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 6.483376458248827, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.9950167726414382, enabled: true}
  - id: 20
    best_fitness: 10
    last_improved: 87
    created: 87
    members: [9978, 9979, 9980, 9981, 9982, 9983, 9984, 9985, 9986, 9987, 9988, 9989, 9990, 9991, 9992, 9993, 9994, 9995, 9996, 9997, 9998, 9999]
    representative:
      id: 9876
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.16707801622022475, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.0141337515641167, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.40701847437580335, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.0398916628239978, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.6622139607898183, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -3.5820783395347267, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.8603154664466388, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.007211596389618, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.7929335305985916, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.37115664778172, enabled: true}
champion:
  fitness: 10
  generation: 13
  genome:
    id: 1397
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8007854392670916, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.03327521992851157, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9198064776940372, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.41782117212664743, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2763101265941177, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08189786907414803, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3275473745904218, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3218274457778627, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5457063801274121, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9996542860625119, enabled: true}
history:
  - [0, 0.27145863207883225, 0.00271458632093465, 0.02700979286124393, 0, 39, 1, 6, 10, 0]
  - [1, 0.27145863207883225, 0.0027145881279430108, 0.027009792679638846, 0, 100, 1, 6, 10, 0]
  - [2, 0.3299810173595665, 0.00904115595185293, 0.04990460147322846, 0, 230, 1, 6, 10, 0]
  - [3, 0.3299810173595665, 0.0073548054173307245, 0.046692294493971095, 0, 300, 1, 6, 10, 0]
  - [4, 2.8167568939480865, 0.031602297181718836, 0.281838893640709, 0, 436, 1, 6, 10, 0]
  - [5, 2.8167568939480865, 0.07370294714759952, 0.41674055778821734, 0, 500, 1, 6, 10, 0]
  - [6, 2.8167568939480865, 0.05635369063950169, 0.3943433559567451, 0, 600, 1, 6, 10, 0]
  - [7, 2.8167568939480865, 0.028167590449263324, 0.2802637701244461, 0, 700, 1, 6, 10, 0]
  - [8, 2.8167568939480865, 0.06752558940742939, 0.403202169365072, 0, 800, 2, 6, 10, 0]
  - [9, 5.653785863282805, 0.1426275433343013, 0.7391343555952694, 0, 985, 2, 6, 10, 0]
  - [10, 5.893154065116305, 0.13501372411093818, 0.8176783737363245, 0, 1028, 1, 6, 10, 0]
  - [11, 5.893154065116305, 0.18071090516283944, 0.8387925393583032, 0, 1100, 1, 6, 10, 0]
  - [12, 5.893154065116305, 0.20251271836381626, 0.7514900018791743, 0, 1200, 1, 6, 10, 0]
  - [13, 10, 0.2017897792080941, 1.1669266488018852, 0, 1397, 1, 6, 10, 0]
  - [14, 10, 0.24463478215228862, 1.2765688676273796, 0, 1400, 1, 6, 10.01, 0.01]
  - [15, 10, 0.15711134485868647, 1.038544481947121, 0, 1500, 1, 6, 10, 0]
  - [16, 10, 0.18974215031667124, 1.190714998051949, 0, 1600, 1, 6, 10, 0]
  - [17, 10, 0.1622331401890281, 1.0243481784873394, 0, 1700, 1, 6, 10, 0]
  - [18, 10, 0.18942738420959265, 1.1571433083141378, 0, 1800, 1, 6, 10, 0]
  - [19, 10, 0.4058622295106487, 1.623463583791866, 0, 1900, 1, 6, 10, 0]
  - [20, 10, 0.27876420838753424, 1.1426890531745442, 0, 2000, 2, 6, 10, 0]
  - [21, 10, 0.5427525031952257, 1.744048428569957, 0, 2100, 1, 6, 10, 0]
  - [22, 10, 0.5766428598441089, 1.7113926272712099, 0, 2200, 1, 6, 10.01, 0.01]
  - [23, 10, 0.8174228255501376, 1.8539349869951303, 0, 2300, 1, 6, 10, 0]
  - [24, 10, 0.8302432290204442, 2.147667526618205, 0, 2400, 1, 6, 10, 0]
  - [25, 10, 0.7111792300181426, 2.026632143038111, 0, 2500, 1, 6, 10, 0]
  - [26, 10, 0.558992349005745, 1.6096755790869437, 0, 2600, 2, 6, 10, 0]
  - [27, 10, 0.3884959403185693, 1.5463680565394298, 0, 2700, 1, 6, 10, 0]
  - [28, 10, 0.5575125470152456, 1.6932146382056235, 0, 2800, 1, 6, 10, 0]
  - [29, 10, 0.7442988083652263, 2.0562175363198967, 0, 2900, 1, 6, 10, 0]
  - [30, 10, 0.7473231044641786, 2.131314581266059, 0, 3000, 2, 6, 10, 0]
  - [31, 10, 1.1016685103492458, 2.786255907007537, 0, 3100, 1, 6, 10, 0]
  - [32, 10, 0.6237748727864956, 2.0322381782548837, 0, 3200, 2, 6, 10, 0]
  - [33, 10, 0.30459966192476473, 1.3803098467160726, 0, 3300, 1, 6, 10, 0]
  - [34, 10, 0.29249305695532035, 1.2750050691534605, 0, 3400, 1, 6, 10, 0]
  - [35, 10, 0.39349809750148723, 1.6596367990014553, 0, 3500, 1, 6, 10, 0]
  - [36, 10, 0.6657317546198394, 2.1260164776538257, 0, 3600, 1, 6, 10, 0]
  - [37, 10, 0.7709112163332832, 2.419300696588911, 0, 3700, 2, 6, 10, 0]
  - [38, 10, 0.7282876314241412, 2.051490528997393, 0, 3800, 1, 6, 10, 0]
  - [39, 10, 1.7045974990301267, 3.0487963596021994, 0, 3900, 1, 6, 10, 0]
  - [40, 10, 1.1513609274193832, 2.6323813882275378, 0, 4000, 1, 6, 10, 0]
  - [41, 10, 1.463045122223078, 2.9706447961990525, 0, 4100, 1, 6, 10, 0]
  - [42, 10, 1.57210987552851, 2.983251886821398, 0, 4200, 1, 6, 10, 0]
  - [43, 10, 1.5222253236935461, 3.0536041334201984, 0, 4300, 1, 6, 10, 0]
  - [44, 10, 1.7242149829994629, 3.226278703291524, 0, 4400, 1, 6, 10, 0]
  - [45, 10, 1.113561092009137, 2.4614127784521287, 0, 4500, 1, 6, 10, 0]
  - [46, 10, 0.8598826976931069, 2.3836030613188144, 0, 4600, 1, 6, 10, 0]
  - [47, 10, 1.6074840212086219, 3.086237017184855, 0, 4700, 1, 6, 10, 0]
  - [48, 10, 1.1502111804116877, 2.711314668185244, 0, 4800, 1, 6, 10, 0]
  - [49, 10, 1.3060919215396103, 2.707204939116823, 0, 4900, 1, 6, 10, 0]
  - [50, 10, 0.8234515578398063, 2.2773269324703924, 0, 5000, 1, 6, 10, 0]
  - [51, 10, 0.7671325535331671, 2.0593687028228187, 0, 5100, 1, 6, 10, 0]
  - [52, 10, 0.5895361177458797, 1.8458297066614515, 0, 5200, 1, 6, 10, 0]
  - [53, 10, 0.5063878724081889, 1.7763987105546162, 0, 5300, 1, 6, 10, 0]
  - [54, 10, 1.051114787559266, 2.5092824465590007, 0, 5400, 1, 6, 10, 0]
  - [55, 10, 0.8735209071409487, 2.1985390231315836, 0, 5500, 1, 6, 10, 0]
  - [56, 10, 1.2537333404649016, 2.7432568717961847, 0, 5600, 1, 6, 10, 0]
  - [57, 10, 1.0647946409474738, 2.533352064587496, 0, 5700, 2, 6, 10, 0]
  - [58, 10, 1.317586342302318, 2.7965475688755093, 0, 5800, 1, 6, 10, 0]
  - [59, 10, 1.1238140256302054, 2.57062914109482, 0, 5900, 1, 6, 10, 0]
  - [60, 10, 1.465980341138806, 2.831322655484026, 0, 6000, 2, 6, 10, 0]
  - [61, 10, 2.6842741020075884, 3.894949271984629, 0, 6100, 2, 6, 10, 0]
  - [62, 10, 1.8439572951321057, 3.2017818082275395, 0, 6200, 1, 6, 10, 0]
  - [63, 10, 1.6426958878160882, 3.082475267028758, 0, 6300, 2, 6, 10, 0]
  - [64, 10, 1.4376067591934298, 2.953306929533505, 0, 6400, 1, 6, 10, 0]
  - [65, 10, 1.6123528086380852, 3.1809760568957106, 0, 6500, 1, 6, 10, 0]
  - [66, 10, 1.6249316654174937, 2.981985610648725, 0, 6600, 1, 6, 10, 0]
  - [67, 10, 1.6036283041005097, 2.859276986665262, 0, 6700, 1, 6, 10, 0]
  - [68, 10, 1.6346524146063282, 3.07943100030497, 0, 6800, 2, 6, 10, 0]
  - [69, 10, 1.3716743721447877, 2.986185137489959, 0, 6900, 1, 6, 10, 0]
  - [70, 10, 1.4528707625921413, 2.8116423991679094, 0, 7000, 2, 6, 10, 0]
  - [71, 10, 1.5182710182675174, 2.8726625186737635, 0, 7100, 2, 6, 10, 0]
  - [72, 10, 1.8202969317962279, 2.9957712925491853, 0, 7200, 2, 6, 10, 0]
  - [73, 10, 1.5468850168862571, 3.043257713279662, 0, 7300, 3, 6, 10, 0]
  - [74, 10, 1.0094629803300765, 2.480814719460891, 0, 7400, 3, 6, 10, 0]
  - [75, 10, 1.0990744950320162, 2.15463065213868, 0, 7500, 3, 6, 10, 0]
  - [76, 10, 1.5692107130853765, 3.2083679585672877, 0, 7600, 3, 6, 10, 0]
  - [77, 10, 1.7453353909685057, 3.1728079316875952, 0, 7700, 2, 6, 10, 0]
  - [78, 10, 1.8738573718449105, 3.1974160587628067, 0, 7800, 2, 6, 10, 0]
  - [79, 10, 2.3023501229822463, 3.614354261942999, 0, 7900, 3, 6, 10, 0]
  - [80, 10, 2.474506553757274, 3.7189118993297803, 0, 8000, 2, 6, 10, 0]
  - [81, 10, 1.2629440423460268, 2.6072654613028448, 0, 8100, 2, 6, 10, 0]
  - [82, 10, 1.5933876896252728, 3.191879237869379, 0, 8200, 2, 6, 10.01, 0.01]
  - [83, 10, 1.6943787581978045, 3.335885573365558, 0, 8300, 2, 6, 10, 0]
  - [84, 10, 2.188552254123423, 3.4451560268873824, 0, 8400, 2, 6, 10, 0]
  - [85, 10, 2.1652010904983796, 3.6278022993283345, 0, 8500, 2, 6, 10, 0]
  - [86, 10, 1.7141513693425574, 3.0892404671393257, 0, 8600, 3, 6, 10, 0]
  - [87, 10, 2.1141373011967257, 3.398713311332792, 0, 8700, 3, 6, 10, 0]
  - [88, 10, 1.6931682488550663, 3.422076528249441, 0, 8800, 2, 6, 10, 0]
  - [89, 10, 1.9683217420179488, 3.430385889863565, 0, 8900, 2, 6, 10, 0]
  - [90, 10, 2.3292401097431084, 3.7246445127941357, 0, 9000, 2, 6, 10, 0]
  - [91, 10, 1.931789859621412, 3.419910694898702, 0, 9100, 2, 6, 10, 0]
  - [92, 10, 2.4588034066198987, 3.8363729222742946, 0, 9200, 2, 6, 10, 0]
  - [93, 10, 1.9547806683147795, 3.372966693950806, 0, 9300, 2, 6, 10, 0]
  - [94, 10, 1.727695908596733, 3.2916412605949317, 0, 9400, 2, 6, 10, 0]
  - [95, 10, 2.049918063705423, 3.4041955307658753, 0, 9500, 2, 6, 10, 0]
  - [96, 10, 1.8221408287775296, 3.397651402244592, 0, 9600, 3, 6, 10, 0]
  - [97, 10, 2.1776746677314502, 3.4137073401077225, 0, 9700, 2, 6, 10, 0]
  - [98, 10, 2.417522882424897, 3.83469201279099, 0, 9800, 2, 6, 10, 0]
# checksum fnv1a64 a1b7f49c1f439862
