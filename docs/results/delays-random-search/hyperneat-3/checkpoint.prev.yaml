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
  selection: random_search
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

rng: 1912563982688024149 15909739544552500902 1878968044929268679 9726842416607580353 17565410555904389736 1574202182288308127 14044312833174281379 18185322690387311678 17453915939765313909 5807345691144395095 15096916959105750446 1101614785413883876 4611833722915884654 17203823662052555015 2599055492229330675 9991193039514620142 11272414368979519422 13964641879679732858 15020265076556896182 4634717236349632404 6157905466270553175 13228937112717730818 13975242220816986851 4359416846849820263 7530875307256855951 5041399101633923985 10534954452423235634 703918526408557924 14025657737481144274 8493457517130303505 12635515417859039664 8941474247021994760 18212117754097356878 8002365163720679500 6616379703049107680 1319955237472155547 9394631517152667329 9558218120157467199 888134052986324645 7110467267452852794 18072207070235082150 8085987350358273081 11345893387445084963 9774270174103522595 8851838678102175882 14493534982226496128 10123885781668492717 8468828671425247774 16760757062119637478 15499203605911393553 799579196511275732 4036298736290037704 12971066587955406836 8612738707457685106 15792530907054353498 17180435357837591348 15862456636458387744 14876729602095673063 14399395088493344340 4822675569676456139 11346839104799574897 4620707129642491980 7278286058823510549 15995820479035001107 80027653879159760 4671243185305300344 14129880680888839943 9945877665381949754 6455985683139166158 2352501633882188795 18109297265852936088 5904747649277964599 196558821403342941 2555312939037111900 15579808671322512544 17866881632896974175 6786369705712486281 3953243090619553430 14707168915369868830 15128842507928166218 12000753035669982189 11370728652479259095 3050464887246860368 6375025847690296508 5594503325080158925 17090313965092773747 1329325306316048014 13853751070160370434 8273167949691561263 7754146843323988716 6036859948575294964 17181073237331890448 13515406321705385412 11160136826654086980 12764042317151165820 9385723829721746053 11952844861589695533 13802842687265598412 15622829731230273105 6311453980863631378 1200615838372149897 11644549479949276800 1993763745422686652 7458719894958310792 14148562612961932034 17186798842380381592 15705754159141909172 15478683181881066611 11766005468114248453 12613063445555785091 13528710961449124201 18277248942868571177 5954575256877431650 6043812714703951896 10716546878174243356 4104547363259195380 15099556991343113701 1598883929398649479 9903065438679237416 1979210736444075554 16667241092006788780 15088288590039361722 728416613881334069 724105339520339569 4746346472546533627 7277046661663987044 16948988466869202971 11993098681599384421 11990157380337370 7133847920464883649 4664533465300943348 2080126563452271277 647865894915670501 218771347816061864 4133804651035573255 14908109888649404087 43419669313470481 9018658183703161960 1251487716962977408 5038115383122569621 5599101510022454446 12851674196399737909 1357673044312364777 10235824794372788101 15644536368225545250 1733895631921074346 14541639298273229651 3613193768623860232 10125890420344432629 1492836449964226694 15757851662755185817 7335372167030108027 15866605242575333950 369875347873759948 7303840310226074596 8061073695410452517 14000946462793537480 14098736466318400808 4332616274298164805 10926408814076022734 3459817706702422702 12046488270086270854 15026477907851937913 6286182890732753233 7632294681096196065 9058220676528138229 756391767616146665 13614354519960430061 18050441728877268950 17940312201391189315 18046394214709885157 2860992327778986394 4799690847577912185 2723320046283184894 1181829837932981371 12775599672041483078 16138467839160510743 10445703764743435420 8828059903986310134 11260501211506676034 10458729754579246395 15608681275587001904 6546912578742294233 17841162481956469270 17164683969361262812 12153531752631953625 17668783690649166924 873566845438762177 16868830093368113812 6980776747827058 4740990626886011764 13827770946135098093 1102391784655418863 14676481607785321231 3190893608320666422 2455153222970036367 16448093653552849553 243197770167900150 4867783606922300995 1103339966317301923 16693263660684075928 6987196130229699675 16429199436214316566 3187356605892985453 1069637787768812355 9727833061769828143 6335220426006810590 13130355286089699171 7108881034510327643 4218004229683435505 9623930538893387908 5863155296519025893 4622026439533050507 12441443047160022464 7380594287869714106 16489860308729154816 14981580543447835751 12551191082203938208 14359977088585612365 9146027350770264023 7841391093136166735 11161052587167709685 10869794139663217840 6891168687834120210 8114982278277480885 12471993831455630788 13995510871531529518 15870309973123024717 3360197707063861770 11402088253368097276 16170037482806424551 6266127802052849771 17973655533723246740 15516806911290330909 6746888430452710255 6983517587666543835 17616962408737493845 12018238719914623301 8360475095755006786 5036671368650604413 6852813433276779542 11012054499230092164 12888810625196706111 15509718051767543947 15133171512914551524 13668177418571347667 9030372169766343317 18202423153640691592 9080496285906870058 7840755963374476592 17697320039441730315 3729256381232794136 810169455743460139 6316316301272290917 8427152557879193550 1807011680833042043 17247701106939011159 5167536568325959522 2400789309162997572 5620703355296415721 7268181257584931938 10031603955019904922 17845194980028610654 429733122266074231 13745761143322843796 8572138660990195909 11668799101571186134 15089132675724911227 14046431589990489016 15779542310103305625 13337040350063243297 15108282388110458283 13133182353370439627 12955988135510807413 7419595863841071420 17733092499216134945 11667419931497164314 5492956178528136802 3793250415113525695 18150810897617511651 7655957213164863790 17765758319757106465 4643225695025423556 6551825356656168355 14417599178519471367 4166572773926976742 16543868772326601501 11849435797628204270 10183198199778496461 3197452758475748131 14394173329193896980 11192487055406939080 9191458183449655542 11790901308519705333 5597135415727717051 600261568299247753 1480220883439811053 11541911711677503935 9381462933299784185 14485884104049057575 17744540644487560839 13833672968678255331 12191350351757091170 12312390048303929339 8241633412546652467 10848210468833819926 17474397974136729086 14624828732246901331 7223148016041879204 996793836217095970 8098754345020387790 12153708088072919782 259
next_genome_id: 10000
next_species_id: 1
threshold: 6
innovations:
  next_node: 7
  next_innovation: 10
  connections: [[0, 5, 0], [0, 6, 5], [1, 5, 1], [1, 6, 6], [2, 5, 2], [2, 6, 7], [3, 5, 3], [3, 6, 8], [4, 5, 4], [4, 6, 9]]
  splits: []
genomes:
  - id: 9900
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8383681646719872, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.319444691229708, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1527979524675478, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5434811378221782, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.12355280271358393, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7182318953489104, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.20967209570454481, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1751142660950309, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1545984922103798, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.15365951050954663, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3976478479744969, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5959812033414695, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.32040619525020597, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7006795284734078, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6962232608674757, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9599725939190946, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.737622561888049, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.21299512599000514, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3764056532505038, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7870466175659645, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5799653679286862, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7957550583548665, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8443632900482811, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9013336586834924, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6445199720499777, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5806481144471336, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3751620957504538, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7182565564547367, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.014214057539574831, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1673642110566842, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7046662380174957, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2824322745414505, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.856384595435931, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3569553176459188, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5522672457715012, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6807215509690734, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3503909904674356, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7229273427008596, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23054307285686582, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.06083541095791811, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.674289525106244, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34656358047728064, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.12080292635707424, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11724990631073262, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7939668899664551, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0835909120781837, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9748748306266499, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.859447263510597, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6073579166130798, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.22635581704404917, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5211597229549239, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6594593450964472, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9599959754427423, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9862684832710757, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5003891728674499, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2722528494541554, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9914820854610134, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.33253979918104126, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5963778271138414, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9698808689858309, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9951123991285411, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3002551498025532, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.44154831935411765, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.05765495800363496, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.06024640891487598, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19604709525211916, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7928418405830513, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3624209239912646, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.878467276160378, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5439572398734984, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7411089660828174, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4461996041059899, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6380144787081388, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8626221655377608, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6607101122443493, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.18258268894344165, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.21446221417886568, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9819713912611361, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7056043402077274, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.22280868176020308, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1614452612347288, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2999564484815347, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8397004222064393, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11496127029332137, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19287651214700374, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5339865996671402, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4330635489724428, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4280975790234398, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7327852390843987, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9177193304611015, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.49621803434281886, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8278463825820359, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7818894074648115, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2610073400499615, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.0013793559258010735, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0031720694224735, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8494834540862013, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8272108155715301, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5198616889156282, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.695307550838983, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.303480584874827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.05973204194083026, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.49514428551938816, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.33828730662800766, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1514617966644487, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4609271912598747, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6323869171359924, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.875194924797231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5983997930261427, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6697240998620102, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3542676094479149, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3589448493595848, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.21991381524733278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9006646592930612, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.47704270614732436, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5586040253017206, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.028925944704552453, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.49709068475233154, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5698003553788973, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.33434705596993575, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9877488775755991, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.26505775958892497, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.45675791361056595, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3631151852092205, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.39859354633400823, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6726449930372178, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7430524217232612, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8957238452401624, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.950074004260447, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8825132128629571, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6119556032878677, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9266853337269116, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5323272855592103, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7994894966736696, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5998184581086639, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1200145436400295, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7498407406915717, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9133557808641555, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.32805208069546854, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.656039391645926, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9718654067951713, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3131584265889338, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6784079638291365, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9087209681185295, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5031501328001411, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8049448169181599, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9049394145428353, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8127360925068268, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.722513271399772, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.236486660887111, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8334426257959431, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1399852214967101, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7601382789192253, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.20342788836310266, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.10136022070566053, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5769026333416167, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.16373307973864715, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4892075358437742, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7487593124025804, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4688817204452389, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9515671156492265, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.023904036653564553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7901265776934578, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5210029518421055, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5240424565165627, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7184253631761082, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.522840040270715, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2533243348192076, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9347117725358796, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.863901684652469, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.547707501313645, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.41520438051340824, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7725275929941025, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7677175581971847, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.03483499614109409, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4583965119828366, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.898188047563641, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.16724419992803674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5604770047792209, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.556546096183471, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7691989335575657, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9457633264192034, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.36801163056555053, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7943302086628412, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.22119113843023364, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.15255969008480497, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8870824756850724, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6259151218007026, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.24351911851156416, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.05921991901252932, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5879974539967501, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.08780367956034607, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5473951005527997, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36111143042619953, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.29014674223339565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8439345660313748, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1781350540379183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.853652742453864, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9066300025725751, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6080373593730215, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.48915757659872217, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.985959197750248, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1456928463079079, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.44194686902785585, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04488034919257755, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6208882405340908, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8917810322817925, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6755146832860193, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1588454493269691, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7809701657078916, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.33422116424130577, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5691990850255964, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.27894297318163286, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06625708116912543, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7526713244406151, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5598470166723934, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5061339644355785, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.021364436570677325, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6379759440520123, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2220524202203522, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7728184637873128, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9757823449148257, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2569368807022423, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.48272816130771923, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.23669709625833057, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1985841267974875, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.19251941350469348, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9528906132132688, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15840902191246098, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.403903927469615, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6533410212724784, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3307949175637137, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5742055352961708, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.15806825290952387, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.15912449082764413, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.92849516434181, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6086246050957962, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3217932526632945, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.30179437782638474, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.319960420440889, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5947602832822019, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.39188450435575195, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.873843567682423, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5606574705930092, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8946519956422185, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6571071311942565, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36428804041427876, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.024226622885501703, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2222260169554109, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3786522197004778, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.33276002158581885, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9159281225285483, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8502207281227472, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.29092336045151224, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08718540115588835, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14295160391821748, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.970071321121748, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4283681814919946, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.31009760397654307, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38691774410432944, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9457604061726193, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.33252391162413075, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.05970212675773734, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3664697630635305, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9463588362452655, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.23289922228684246, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7470123431933169, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.17458329009236895, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2850145281484495, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.15986667976739133, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8392284808279113, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.31838039188342293, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.007674577597884813, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.028511119432348853, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9647748926472466, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.29885149229887054, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5956972268943468, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.38943572007528804, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.01267462804730446, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.29150157568091073, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8522835276645209, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6362925132566402, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.26345263983426337, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.41255169334788944, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21534751777703076, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18835527421890697, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8386093801184051, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7755016559402956, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.34310340516421345, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.17545658182604473, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4034877192762507, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30430296197552864, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9842138488535574, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.08732905009115965, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.614932977471385, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7861776044902287, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6915306747755763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.004808078418128581, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6904173424369793, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8583756003995644, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6860466243782348, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9568599611377904, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.753576535436524, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1767498998978465, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9892223690523092, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.19832961959626583, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5901541403896582, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.14404663304535137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6427245670409081, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5458564397018173, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.14237287003677168, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.21349984122965293, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6082035043557863, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5008504169352326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.037330272753805405, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8874513582937054, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12182518780312646, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8267330855033328, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3372702604949225, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6268520128304327, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8060385868779483, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.24009341997263633, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7221623732573164, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10972935529223204, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.42469191584600896, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.24545705748376623, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6028219378766091, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.938409518072093, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.37219453917616807, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9842339378339244, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4994182981885744, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2379243415118577, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.04336331445488839, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2697655917648527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1578652586488387, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5318109440380105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.25080124323041963, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8339879258252954, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5132027366341623, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2153055770550818, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6544911252175247, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5347175426436961, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9618801625658733, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.31230209953050725, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6903941774451614, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7790294344877549, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.00365448084095088, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.47583621453770464, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7511118107535919, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9143813503208109, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6869586173905788, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.610447074406518, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7317710298610258, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5514632870826057, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.586794522561245, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13031567275335498, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.42679961085709506, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8215252794958208, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2821040829344108, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5562484382099033, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7383329009617212, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5669986878867468, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8267520406298607, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.39169876323035213, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.46144869467168936, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6081579863844044, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6068232164583622, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6282556204672847, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.0578387493059862, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5633379111096768, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.48130373310502317, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8821478158429901, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.39697349567288454, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7728673532276451, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5640569049497506, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2413940271775974, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3262875756610406, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.02189041269362013, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1783159382140327, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.21154908773042758, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.31661522347639837, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9043516427097062, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4316658257951329, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3673428090781008, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09464600338912343, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.26052372316770556, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7896561205609078, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02446909773606243, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.44492758085731854, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4414967427495353, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.12394762096305167, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.613357779499158, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8149395611269032, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5310187255336354, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9177623499738521, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08612127886914656, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10607026158970356, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4766696501827259, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8625869097918468, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3981894801248276, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5150986486310505, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7254662331901747, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.01860301105329687, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.18201626813077731, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7948436564982662, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11309874451982038, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.033075643295496615, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7895759459854701, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4986300111016919, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5697454594233049, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.38937564108438516, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7127041657259578, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7406752965445043, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3217927342976181, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.33057842269363014, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2488459888604866, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17487246205831286, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8042970783692152, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.15594311734497612, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2777604470682544, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4965305464896943, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9890622048772832, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4682493855035088, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.024045188110745075, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3052744592701686, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.04865788160089357, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6074903277384298, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2886033007319613, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4035133344415651, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5205776262715498, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2669838266180311, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1524283526848893, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5979799737753584, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7409840727448966, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8004785305790474, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6740188282648207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.44388799620070074, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6630367804526132, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2708965323067347, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08869300040437, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7810914544211358, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9422792554194845, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2918616293777676, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6023555231560607, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8676383782750805, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6452942430759154, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4368217511556367, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.005341207016825278, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7957116695999904, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6371291817245632, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8066213201628805, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.02125457701059541, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.10214475180679994, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2890114200105909, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8145603534814487, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8907167747961975, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.01581486500809537, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4359786202059226, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.38996836862946327, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2461908561025048, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7427726949086004, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.47365579053620954, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.47837272199781333, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.531823187841759, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8211542977518937, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.17057158401537498, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7724716915579655, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2719535679891649, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.89710835817345, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.15738319560995628, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8817719126430226, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7650093986425697, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.769980008892553, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2521660697886057, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.001563999756784229, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16607616340295772, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9381307806335417, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8956883212579763, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6076091294700063, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.43094720125788544, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.36184271479582586, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7148965060381196, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4020156757645068, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.494585848638901, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3687814552540958, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.379833194987232, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.40717291629446994, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8699002829959137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5405679577735167, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5679356604960935, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.41081032019745, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.24184020451927446, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3504090574302552, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9355326630511016, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7757333405532727, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.23476137856552182, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7462698678035731, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5142726272364104, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.26559006627418746, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1891436582841528, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7667318438440716, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15691539987116832, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4523544030724136, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8883491848213558, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.39823249269894023, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6401443762465175, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7001892141631749, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8933899691449647, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.42361080462564416, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4127738960012659, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5656395470286328, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5837269420794304, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6518341247067791, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1267512365761443, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3619320399619015, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.47731676359856356, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6182977188680903, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.18369478841852205, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9927336947947845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.269094035010478, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.03699450326689102, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5426052674042905, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3577973457774166, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5455978744802581, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.23691240590316598, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9245767895614152, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.46342068758842814, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3145577851465404, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8795386147738198, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9586670982974286, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5320000536234519, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7460602060683585, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7380985454392548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9386171250472153, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.63765207683117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6396430736483392, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7304600946326285, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4150846783842346, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.30585712718024305, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.56612842019539, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24052045155213042, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.948948280826275, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2484022981941676, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.010292287580787596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7633411871796392, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8137417134068918, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9664943598411733, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.06653607343871593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3874829724323723, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1481819483587472, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2615945157624835, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5583560598440926, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.574783666397183, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4241340019495714, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6292476415110284, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5163827289474119, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.951914394845446, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7510267485283098, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8899372470240507, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5916082963248521, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4785155449071117, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3096667479663484, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6235149562314917, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9462970462392621, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6211898082343736, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.753179198439857, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4792813570590029, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15537720028876345, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3222126102747338, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.49669608166871204, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.566228658922113, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.12023332912804396, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.23791993984547344, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9273126601705624, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.015569924270845137, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8196130953822085, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3319341989206117, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3426140923854071, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4960932622441181, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5091316395323255, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3820637839187859, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6290331605424189, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6568323943540242, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6051164463090353, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9338898957709931, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6577142804531186, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3928407260407236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4287199003581408, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4281708708282572, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7229010489370633, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.441868638698377, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5435490065553286, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6790510919500565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.19242466862350338, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.34039974300991527, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.42361617288753806, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08753402544281297, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5050432958457989, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9509456817317476, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9784091877509737, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8322850090833085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.883307842649766, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5191502276750919, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.09731838822150629, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09578259593895155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9088854010658904, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.24928770449517024, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.27249465307333454, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.034780469006938874, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2727962775375352, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.26900016570796303, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9787429149837237, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5170692214019459, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9106586780719002, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.13717171325015798, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09065005135520177, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5959480501484482, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.26999709967752183, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4253784119888515, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4049202580089193, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6797840677099976, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.025270334150354845, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.08971532486030842, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7403441093103125, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6079963751835387, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08071210276163288, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4037158634453215, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2654408162637236, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.46583443732197205, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6255042064117966, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.26518891948137924, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.694806999262435, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0033930220553215484, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9444041554240439, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7083507396762749, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2558436514110205, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8497034352480515, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.48000994334379987, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.27491379887792333, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6017071670834622, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4682025397063325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6389120561456503, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7178990221705843, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8196431182032013, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.30298274292079075, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6739611767491145, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.06652397626743922, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5658806432382755, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8002389805165964, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1459118456786106, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.47072047656493665, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6724633735935175, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.09036221244782006, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.25235282014655813, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5386780669627207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8671595308641475, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.280705360097276, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.689352935394373, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.03487757291978433, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.511718167335931, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11755549943507804, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8779205454890331, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.184949632043927, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.964949055996853, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.016918323359855103, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2954307024864036, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8913408060793169, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6737429998549631, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6379034632145593, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9694661542702361, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9637563090899852, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5846737048469339, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3681965569251693, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8216142678241549, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4178685277974048, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7286199787391223, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.42174622561799957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8428252675739454, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3238613356966511, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2867974890152436, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.008921553489591005, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.13210830675830398, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7355857394546417, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4196055639084908, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6337843012379645, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9701230498087123, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.38093486011010813, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7934141615752188, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8152321799542048, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.887915144129704, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.10736468104939201, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8219595326529143, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2638454118094915, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.27060104122742246, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5614832405488639, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7710802176595306, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5378368815274506, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.43401780232395826, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8185497800115804, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12475044805187374, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07561801898740561, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6618637745039402, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.052852737825217044, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8163876739833393, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.49790620103126293, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.09244482165625012, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.49738553211509395, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02682818190809111, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6579380632261653, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1900171718736019, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5630034167778115, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4591490414144508, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4747442730813627, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8772722243075415, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.015337625682757539, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7725463990248083, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1151252130165128, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2817492626781746, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5384499442711066, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.13801710020456803, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.257366350697787, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6821989577773517, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7532996477300462, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4669815164861115, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.458828828896205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8728550617401811, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1575809155486123, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6930067369374084, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5193733406574323, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9313315521636585, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9676215061703906, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.43015687686887705, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7603736385963966, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.26468539416655035, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6374836774969606, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.49389445474312077, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8493434014470558, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7267837021051831, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5172850617814944, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9603804386365882, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8513583323168648, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8365968250163835, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5915716146375609, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4821170351216293, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.702634679685828, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5960700193113981, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9946224095218121, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3957823522908166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9537646147134076, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.40679860065893925, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8543349231347774, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8984594150460972, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.006868330708283077, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.36950416402869046, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8044142262318648, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.768815498043071, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.38229122063725995, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.00726783964250588, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4756682688085787, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5609486832284185, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5375796492947602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2082106706507767, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6149869529995287, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.009894111462277033, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.060830469670142495, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07604578302874199, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5294993429520223, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9488891166255877, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3441009399457444, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9858256653073869, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.17036151363697982, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.690939152082829, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7121616290282629, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.38176114181608467, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2703401148645348, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8647857875139786, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2663384049635529, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8442904103820541, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4165049290516485, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4352201454749194, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.752753519933107, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5676285243795134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9499438221720458, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4849906508996822, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8808575131850007, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6992094009919805, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8138550141667102, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.20244319853474457, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6068702984959042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.44252172684254965, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7460606082080294, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.440966120107952, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5702436052607038, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3137732743881543, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6718915082757251, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.17864746130093456, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36468045424177764, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5667105430686714, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7056828361677141, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.36267514058822825, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35232998017787476, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4078030571230442, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4026828586654674, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4086028417061729, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7523678519476193, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4511525836610131, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4813160018620224, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.835726763537177, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8023183244722614, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45864186259872586, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.40707916703734504, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.18121684038057206, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8208698435091846, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5151817554843918, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04598617806408023, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6489246201218608, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4796555680709065, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.22851870113257533, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6379240132600696, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11813087970646974, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9662464127325203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8213402155431269, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.91925638340947, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4288175723092298, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8723046526369558, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.38016713772471467, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3777465955452355, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07127103881919727, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5655581760471324, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7964311564786843, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.17579711214823757, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6414497998008575, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2676367293535835, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9076358628559298, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6155473635338564, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9535448935839923, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.22814938493502068, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8565671906615233, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7237160090941328, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2645421354980191, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5021304410107581, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8990554998121367, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6404660930949859, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3090039562960447, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.843644902633228, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8833130527194171, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.564593407909205, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.769828731456792, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8081668307157404, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2690342772888654, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.32636676537336884, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.12448992568636541, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.028790581992997666, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.21452231686661904, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8888394140650413, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8662685189035642, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9855546373625863, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7824651285017861, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8836248630597829, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6108533675958361, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3813980997252644, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.28127260652563213, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.49913252156746846, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4300602614433915, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9432002019567174, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.333564346156904, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7754311283490103, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1712498190747469, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5872518245214737, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7909692603035636, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3638335476079049, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4301158013525357, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.08623982201659519, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6210053470113377, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5023538655311011, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8137870408477446, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6754810642250584, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1735650062789349, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5534381167930968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8553971393550004, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2893862573677106, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7389047208405173, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7922425625825402, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5630131542036225, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2179458492880475, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7086342466384936, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5567734565565547, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2391767318271596, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9626988761911461, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.44407116253257284, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24024620838926514, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6939717539643495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4990074167894012, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9887610410792533, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7733591123286769, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.40938728069356745, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7185438852592245, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6355921645142786, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9292804449072394, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.19247207780941356, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.45474155182579956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7696246424197535, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03830963448532354, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10082705136088221, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9942151247405417, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8506731169725024, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4696179170990742, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2722942629606755, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8923133200083226, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.04951748904544573, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7310092766449825, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7353612004839984, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7087892257905857, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8721044028622618, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5107487544566878, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.48253517347309693, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9246937240318276, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3276118717336822, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7159672745796632, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9815777289240355, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10448765064707799, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4532851840779646, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20442430580772042, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7952956575235852, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08868153229941567, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.41360345812175914, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8261826310829328, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.20172399087742465, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4207605013799336, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12281437080771807, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8667656193459672, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3717055260894484, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6708030885760574, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07794022583443194, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2600346793749575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6624525883269541, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.012569694264035425, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9389806592767145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8254218783003076, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.569245594667076, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.47931404966021374, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7043907910105855, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7789694107090066, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8963120934433781, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20211481828379152, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5380585815133936, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.16617452323657478, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4687478199682942, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8420215894555374, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8902741899950664, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9849524145791981, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3877021378099681, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5720011007132304, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4114446360157702, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0036857216428385353, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.016373494529811072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3277956670871196, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3381791548062989, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5879661003130097, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9623967141273784, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7772537261393904, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.03118002405425302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.10872603103790124, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5306604960111201, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3534424857094227, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14647266162481176, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3746919913355047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4905520203066249, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.13318863256794566, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6999755447663611, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5541424952648799, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3536429934322112, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.08812826744416768, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6932428483641375, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4545020322439912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5476197963299083, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7760924886350713, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03294119207597501, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7554644087952858, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5423279123688449, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.43996153406619576, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9286250484803287, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5385988227459417, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5108010935370499, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3276365391516438, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.48324013225333395, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2581799134688303, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09653085467300682, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9214097838654547, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6128724405318153, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.10216556055375148, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.14898599363541676, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.019472854946143148, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.28976692011778993, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.20937281510135342, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9616486999228149, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.015064891034283656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6320810961892871, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3672329423134555, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3194347139059195, enabled: true}
species:
  - id: 0
    best_fitness: 0.6439591888235279
    last_improved: 47
    created: 0
    members: [9900, 9901, 9902, 9903, 9904, 9905, 9906, 9907, 9908, 9909, 9910, 9911, 9912, 9913, 9914, 9915, 9916, 9917, 9918, 9919, 9920, 9921, 9922, 9923, 9924, 9925, 9926, 9927, 9928, 9929, 9930, 9931, 9932, 9933, 9934, 9935, 9936, 9937, 9938, 9939, 9940, 9941, 9942, 9943, 9944, 9945, 9946, 9947, 9948, 9949, 9950, 9951, 9952, 9953, 9954, 9955, 9956, 9957, 9958, 9959, 9960, 9961, 9962, 9963, 9964, 9965, 9966, 9967, 9968, 9969, 9970, 9971, 9972, 9973, 9974, 9975, 9976, 9977, 9978, 9979, 9980, 9981, 9982, 9983, 9984, 9985, 9986, 9987, 9988, 9989, 9990, 9991, 9992, 9993, 9994, 9995, 9996, 9997, 9998, 9999]
    representative:
      id: 9803
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.3029156046680639, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.21601775055793904, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.9805812505426073, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.7038492012058704, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.15526482987428003, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.1632052417180332, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.7266819485734193, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.5494758965947377, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.3284293960898732, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.2798973061632126, enabled: true}
champion:
  fitness: 0.6439591888235279
  generation: 47
  genome:
    id: 4793
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4160964373367291, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6795136340845731, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.26939241800551317, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.38141858671337747, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2813962972049082, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.15345284802453318, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5479696500477449, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.061188718763706795, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4424655915704909, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.12995869421368011, enabled: true}
history:
  - [0, 1.0536635950749549e-132, 1.0536635950749549e-134, 1.0483820400361766e-133, 0, 86, 1, 6, 10, 0]
  - [1, 5.678095746906325e-292, 5.678095746906325e-294, 0, 0, 179, 1, 6, 10, 0]
  - [2, 4.67798142608622e-161, 4.67798142608622e-163, 4.445517498970155e-162, 0, 261, 1, 6, 10, 0]
  - [3, 6.722303213283694e-39, 6.722303213283695e-41, 6.688607245638744e-40, 0, 381, 1, 6, 10, 0]
  - [4, 4.1897008937463674e-156, 4.189700893746368e-158, 4.168699754510899e-157, 0, 493, 1, 6, 10, 0]
  - [5, 0, 0, 0, 0, 500, 1, 6, 10, 0]
  - [6, 1.2625226961213389e-200, 1.2625226961213388e-202, 0, 0, 622, 1, 6, 10, 0]
  - [7, 7.848106746528372e-136, 7.848106746528372e-138, 7.808767617867437e-137, 0, 789, 1, 6, 10, 0]
  - [8, 0, 0, 0, 0, 800, 1, 6, 10, 0]
  - [9, 2.1612297043495524e-281, 2.1612297043495525e-283, 0, 0, 973, 1, 6, 10, 0]
  - [10, 1.2571989763649068e-200, 1.2571989763649068e-202, 0, 0, 1085, 1, 6, 10, 0]
  - [11, 7.134714483348437e-184, 7.134714483348437e-186, 0, 0, 1116, 1, 6, 10, 0]
  - [12, 4.985470363937103e-193, 4.985470363937103e-195, 0, 0, 1201, 1, 6, 10, 0]
  - [13, 2.0600726938973423e-264, 2.0600726938973422e-266, 0, 0, 1342, 1, 6, 10, 0]
  - [14, 1.1122434041277668e-54, 1.1122434041277669e-56, 1.1066682141118305e-55, 0, 1440, 1, 6, 10, 0]
  - [15, 0, 0, 0, 0, 1500, 1, 6, 10, 0]
  - [16, 3.162822084269438e-225, 3.162822084269438e-227, 0, 0, 1609, 1, 6, 10, 0]
  - [17, 1.234784687159995e-39, 1.234784687159995e-41, 1.228595251255824e-40, 0, 1726, 1, 6, 10, 0]
  - [18, 1.0746369537803098e-91, 1.0746369537803097e-93, 1.069250268461935e-92, 0, 1873, 1, 6, 10, 0]
  - [19, 0, 0, 0, 0, 1900, 1, 6, 10, 0]
  - [20, 1.8809160985957992e-124, 1.8809160985957993e-126, 1.8714878883544191e-125, 0, 2024, 1, 6, 10, 0]
  - [21, 5.461089904921308e-23, 5.461089904921308e-25, 5.433715848306482e-24, 0, 2174, 1, 6, 10, 0]
  - [22, 6.263436880254093e-299, 6.263436880254093e-301, 0, 0, 2212, 1, 6, 10, 0]
  - [23, 2.7412365030285566e-168, 2.7412365030285565e-170, 0, 0, 2312, 1, 6, 10, 0]
  - [24, 4.1086012622522157e-69, 4.1086012622522155e-71, 4.0880066400213534e-70, 0, 2409, 1, 6, 10, 0]
  - [25, 1.971419094124642e-18, 1.971419094124642e-20, 1.9615372319261345e-19, 0, 2527, 1, 6, 10, 0]
  - [26, 1.4895948468332062e-12, 1.489594846833206e-14, 1.4821281589778027e-13, 0, 2627, 1, 6, 10, 0]
  - [27, 3.0104943500089203e-221, 3.0104943500089204e-223, 0, 0, 2705, 1, 6, 10, 0]
  - [28, 4.918118289151896e-13, 4.9181182891518955e-15, 4.893465911910441e-14, 0, 2810, 1, 6, 10, 0]
  - [29, 5.620583176774646e-184, 5.620583176774646e-186, 0, 0, 2941, 1, 6, 10, 0]
  - [30, 8.36504561273065e-93, 8.36504561273065e-95, 8.323115295490824e-94, 0, 3041, 1, 6, 10, 0]
  - [31, 0, 0, 0, 0, 3100, 1, 6, 10, 0]
  - [32, 8.891064755171365e-216, 8.891064755171366e-218, 0, 0, 3240, 1, 6, 10, 0]
  - [33, 6.362737269383541e-96, 6.36273726938354e-98, 6.330843648646707e-97, 0, 3311, 1, 6, 10, 0]
  - [34, 3.1140309630814823e-67, 3.1140309630814826e-69, 3.098421687027102e-68, 0, 3439, 1, 6, 10, 0]
  - [35, 1.9400453685859214e-43, 1.9400453685859214e-45, 1.930320769159867e-44, 0, 3518, 1, 6, 10, 0]
  - [36, 6.693824913114811e-140, 6.69382491311481e-142, 6.660271694740549e-141, 0, 3686, 1, 6, 10, 0]
  - [37, 5.663596705467889e-203, 5.663596705467888e-205, 0, 0, 3783, 1, 6, 10, 0]
  - [38, 0, 0, 0, 0, 3800, 1, 6, 10, 0]
  - [39, 5.3324392799539865e-95, 5.332439279953987e-97, 5.305710092688094e-96, 0, 3927, 1, 6, 10, 0]
  - [40, 4.904761816134241e-283, 4.904761816134241e-285, 0, 0, 4095, 1, 6, 10, 0]
  - [41, 0, 0, 0, 0, 4100, 1, 6, 10, 0]
  - [42, 1.1089516457385583e-126, 1.1089516457385584e-128, 1.103392955868577e-127, 0, 4238, 1, 6, 10, 0]
  - [43, 1.5884025328407867e-130, 1.5884025328407868e-132, 1.5804405652449193e-131, 0, 4355, 1, 6, 10, 0]
  - [44, 4.01388783762212e-165, 4.01388783762212e-167, 0, 0, 4416, 1, 6, 10, 0]
  - [45, 1.0221470957074167e-10, 1.0221470957074167e-12, 1.0170235191038985e-11, 0, 4571, 1, 6, 10, 0]
  - [46, 4.1523367450141214e-168, 4.1523367450141216e-170, 0, 0, 4632, 1, 6, 10, 0]
  - [47, 0.6439591888235279, 0.0064395918882352784, 0.06407313028887798, 0, 4793, 1, 6, 10, 0]
  - [48, 2.256413243652214e-13, 2.256413243652214e-15, 2.245102830354946e-14, 0, 4805, 1, 6, 10, 0]
  - [49, 0, 0, 0, 0, 4900, 1, 6, 10, 0]
  - [50, 1.0344672656367904e-152, 1.0344672656367905e-154, 1.029281933406642e-153, 0, 5024, 1, 6, 10, 0]
  - [51, 7.293764328717571e-76, 7.293764328717571e-78, 7.257203876290381e-77, 0, 5170, 1, 6, 10, 0]
  - [52, 6.690711486083063e-97, 6.6907114860830625e-99, 6.657173873957611e-98, 0, 5299, 1, 6, 10, 0]
  - [53, 2.9627866247698817e-185, 2.9627866247698814e-187, 0, 0, 5350, 1, 6, 10, 0]
  - [54, 7.071406753122258e-84, 7.071406753122258e-86, 7.035960882027562e-85, 0, 5491, 1, 6, 10, 0]
  - [55, 8.300997541681333e-47, 8.300997541681334e-49, 8.259388269425856e-48, 0, 5544, 1, 6, 10, 0]
  - [56, 7.071406753122258e-84, 7.071406753122258e-86, 7.035960882027576e-85, 0, 5619, 1, 6, 10, 0]
  - [57, 3.6139195433102e-20, 3.6139195433102005e-22, 3.595804544307742e-21, 0, 5799, 1, 6, 10, 0]
  - [58, 1.4659860100222593e-96, 1.4659860100222594e-98, 1.4586376629462068e-97, 0, 5845, 1, 6, 10, 0]
  - [59, 4.904761816134241e-283, 4.904761816134241e-285, 0, 0, 5910, 1, 6, 10, 0]
  - [60, 8.656096227156995e-265, 8.656096227156994e-267, 0, 0, 6076, 1, 6, 10, 0]
  - [61, 0, 0, 0, 0, 6100, 1, 6, 10, 0]
  - [62, 0, 0, 0, 0, 6200, 1, 6, 10, 0]
  - [63, 6.130952270167801e-283, 6.130952270167801e-285, 0, 0, 6362, 1, 6, 10, 0]
  - [64, 3.6925623087657054e-63, 3.6925623087657054e-65, 3.6740531079553004e-64, 0, 6432, 1, 6, 10, 0]
  - [65, 0, 0, 0, 0, 6500, 1, 6, 10, 0]
  - [66, 2.929788863738355e-85, 2.929788863738355e-87, 2.9151031127945443e-86, 0, 6651, 1, 6, 10, 0]
  - [67, 2.4783631680478667e-189, 2.4783631680478666e-191, 0, 0, 6779, 1, 6, 10, 0]
  - [68, 1.3240205559218823e-56, 1.3240205559218824e-58, 1.3173838196131958e-57, 0, 6898, 1, 6, 10, 0]
  - [69, 8.1419142854e-313, 8.141914287e-315, 0, 0, 6935, 1, 6, 10, 0]
  - [70, 6.508652779188763e-117, 6.508652779188763e-119, 6.476027747781884e-118, 0, 7027, 1, 6, 10, 0]
  - [71, 2.7442675236975925e-24, 2.7442675236975923e-26, 2.7305117101388028e-25, 0, 7138, 1, 6, 10, 0]
  - [72, 3.4101438945902743e-37, 3.410143894590274e-39, 3.3930503338431617e-38, 0, 7241, 1, 6, 10, 0]
  - [73, 0, 0, 0, 0, 7300, 1, 6, 10, 0]
  - [74, 1.1412838543325475e-83, 1.1412838543325476e-85, 1.1355630972335063e-84, 0, 7455, 1, 6, 10, 0]
  - [75, 0, 0, 0, 0, 7500, 1, 6, 10, 0]
  - [76, 6.82664697018562e-153, 6.82664697094379e-155, 6.792427972889037e-154, 0, 7627, 1, 6, 10, 0]
  - [77, 3.0135139624789296e-13, 3.0135139624789295e-15, 2.998408534211923e-14, 0, 7765, 1, 6, 10, 0]
  - [78, 3.869707366253283e-94, 3.869707366253283e-96, 3.850310214700966e-95, 0, 7864, 1, 6, 10, 0]
  - [79, 3.945282205193347e-58, 3.9452822051933466e-60, 3.9255062300076936e-59, 0, 7907, 1, 6, 10, 0]
  - [80, 1.1412838543325475e-83, 1.1412838543325476e-85, 1.1355630972335063e-84, 0, 8057, 1, 6, 10, 0]
  - [81, 1.5754270333528693e-83, 1.5754270333528693e-85, 1.5675301062642573e-84, 0, 8182, 1, 6, 10, 0]
  - [82, 1.862743774012543e-164, 1.862743774012543e-166, 0, 0, 8232, 1, 6, 10, 0]
  - [83, 7.820433611868853e-89, 7.820433611868853e-91, 7.78123319653586e-90, 0, 8363, 1, 6, 10, 0]
  - [84, 9.407246141653055e-67, 9.407246141653055e-69, 9.360091728714514e-68, 0, 8451, 1, 6, 10, 0]
  - [85, 0, 0, 0, 0, 8500, 1, 6, 10, 0]
  - [86, 0, 0, 0, 0, 8600, 1, 6, 10, 0]
  - [87, 0, 0, 0, 0, 8700, 1, 6, 10, 0]
  - [88, 0, 0, 0, 0, 8800, 1, 6, 10, 0]
  - [89, 9.36264434848045e-10, 9.362644348480452e-12, 9.315713504835342e-11, 0, 8970, 1, 6, 10, 0]
  - [90, 0, 0, 0, 0, 9000, 1, 6, 10, 0]
  - [91, 8.225340322773917e-148, 8.225340322773917e-150, 8.184110287086558e-149, 0, 9197, 1, 6, 10, 0]
  - [92, 5.5135763584895285e-43, 5.513576358489528e-45, 5.485939210225156e-44, 0, 9255, 1, 6, 10, 0]
  - [93, 0, 0, 0, 0, 9300, 1, 6, 10, 0]
  - [94, 1.022058630130654e-26, 1.022058630130654e-28, 1.0169354969664058e-27, 0, 9417, 1, 6, 10, 0]
  - [95, 9.152387059361847e-18, 9.152387059361847e-20, 9.106510143602241e-19, 0, 9548, 1, 6, 10, 0]
  - [96, 8.000630957149872e-181, 8.000630957149872e-183, 0, 0, 9664, 1, 6, 10, 0]
  - [97, 7.306095191432482e-24, 7.306095191432482e-26, 7.2694729297803995e-25, 0, 9755, 1, 6, 10, 0]
  - [98, 1.6894928086279098e-33, 1.6894928086279345e-35, 1.6810241196667533e-34, 0, 9839, 1, 6, 10, 0]
# checksum fnv1a64 cad6657a7ad897b0
