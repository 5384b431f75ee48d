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

rng: 18354470186668018824 15382195345419961865 13413602970996334390 2821004829412101208 3134714969260438431 9157371195716874718 16658222834714667224 13126506049737115251 1384919659633858310 10956441949080239825 8615259048876474854 8033800815689401958 16666440950953988801 10997600538152934882 6746126799181264537 10006870399985932193 8513041552142646234 3085895937090864855 13017278899452590974 486502195109735811 7434034060250753848 14130427368350844962 2803997871724621006 7970540059683930769 10232269692565704972 16896587161681393074 11777161489410857917 16834190321859926314 13356308618917528281 16806912992006939222 706681775261791034 14997097557173827550 7251782921695839354 1963651300492095360 8177723797701857400 15696191837522573700 17361539073891431909 10329371723159346840 14405401027852028306 13276798370910528107 5059055872017424615 2955592466060123248 5716830444664585692 14354357212822607342 7303052082730000078 275565564045156595 10262976617615160004 9533817960086371444 7212617810017814972 14333844270189037006 10474958692783314866 16849859076593024919 11517423223860208678 17248338838457605840 13042673016096313197 11188878879928850846 14210356253788323797 7432022097937202262 18276800392844194031 10670940510359091102 4958582543095725788 8971075349711849615 3630278235027939379 4853536148208804908 6225812181886884607 14158023717733287107 3055745652408023319 11375918435870514323 7438990383924448642 13382312497414053706 5176404657397184497 13039855752499185955 13961462424446933472 15214626675446748829 6853937089290325991 17278796511503763280 7920475133684939914 486281313254368118 13804584248106105855 7299583979134413912 12248746975261817868 9797183016299345481 2972828876379317773 6324597264173642821 13338339464660170745 6878712494460462286 12184865569331942827 14263777757703198300 12899285176107584081 10053894506320687620 18073512932663255475 11727269192298955864 11821182326422019175 14608505829500721540 12272034034500900771 6127907811784831735 11035740432519305426 16958716516453184894 5252496640113246096 2545899958272793270 12671465903620163189 16704420576488421641 9735046534326204643 17257438147045730275 9376028062336120949 16245133936164353285 6138072529511642777 7918533022147210186 6195387912055598882 2814580399534874348 8723699447446426468 1555568569080261558 9518011692666768167 6397203617732507630 8376999340210935431 12614533460955755314 14884500410324085014 9028536671347841691 16474035062474297745 14671266904241273686 9136834602263300514 8845002295990244100 11606396467073280091 14713244291593216843 14855889106194735733 16570790192344710076 10939306095460381739 16901775140476497607 18309147300486246770 9862686827919114885 13916688587987681242 11139385526041129564 16759189982506050923 14315138971095354071 6854723321421536758 9468265046685589207 10729718822665376430 10781487046440688374 524883328639816076 16130509901250650093 10362862322147252457 14572919364043043594 3395487926690826297 3003692784668143269 15496587565936443879 8919300860806443832 6419066161612612440 11276068997405144362 13224698230779984109 13256513229793787837 12083744468742103747 11382643075419471180 17332214991791372864 7249041959672687510 10898983124734774760 9189485845548915218 8825054352202280111 10295914989274842621 8181646821747682087 11851918102627864363 11459852049066309635 1493209569960346332 8138096495424254861 8268830389868469216 12806686411400333130 4969992190674859343 2653463726190267586 6345847513567394695 15951735564287086943 16454987045808650167 4217936356750612796 10738138614601230125 11625888319627502095 914520182937839514 12591487299505188123 14439192303742063975 18296426292710830672 3912249532933313952 5659173205937150967 13063102377352418989 12784809375209691775 9556752014910973554 11765949311016553904 745255755461529132 13362438182542048686 15831599497892798619 5973978962007483182 16999650185059399935 10911633236596089230 6273415704358106974 8751262686445838751 4112648094705253549 12663256500538696431 10128093283003784066 14358200256526543897 6008426212992890513 14371194460286228665 11857286890105540862 9291229471125247577 1301666428322791872 3222211483017689254 14410944554105871570 4849825693052688726 16145537531340720815 1576608411528470866 7970437906194873555 16834586145202501489 6572958755889239534 3203935156473299394 14803940102170387392 13473800929698460354 15474558858736842040 4096757993036098809 16529427442369411170 12285370014600712644 16306420367789759009 11286290865703241133 13257817347127631764 8693759403290226764 18268189091700420901 8450578580546525386 15939114256384548956 4623937524160178300 6081814323102398706 4005399503165026581 7736820736599602922 11042374297315705134 1995080057604991928 11469242172073231664 764449761303946484 15004482012370182086 7394562599745431745 3030687800025473748 4749207612238059998 6371362291419421264 8486906787427423338 16639975510576780649 12982620659113916657 17383028069181865767 8780973593713322066 16959388773164341406 18205881835759041249 6694261514524996960 7708217563970981027 15709394942867173705 13801059051773717332 1235873169519409222 12671110999028597263 5643843560351873209 250406307064358198 433291031947236452 2519932065569475605 14240038141814033731 16784477595828343889 14057485268175692782 7403425354245503794 6395717942973458363 2617582034030971988 12379846688352313305 16065029868679270440 6164669795505804984 15010057582470055556 833969919498255899 2514629238916027297 8259944124267897176 11503884981981252831 1939217362169512495 64070026959055068 12345894063044616953 4166436751400621348 10101473954903809586 7250916619502780475 7729635598518469396 2610540150635920994 3890950398853144095 3491740074742489517 12913853094030476700 2755631506334985646 11271093804706012817 17683304964730235200 10471295929915531516 16750931873319621162 6838640204573992564 7024636214498410161 3711605511146304413 12886050871803911045 16144722761215499442 4589977208059994242 13232497158636363397 2357182156690121107 10906516685882616906 13543603755730150795 7424623322606448740 3208301191310587654 9324595520483808516 14114161132986428391 10234242865480677002 2637917747170363982 8590148077372369262 1374988906675545144 16180050365603640756 4959993557690024700 268107977299985316 9171793710834675756 15101648404248465963 3916371656750586210 13144319148928736198 2117022324761873299 9905033654834672727 79183274628143417 11867770913451837255 6946022346314513494 230
next_genome_id: 10000
next_species_id: 19
threshold: 6
innovations:
  next_node: 12
  next_innovation: 20
  connections: [[0, 5, 0], [0, 6, 5], [0, 10, 16], [0, 11, 18], [1, 5, 1], [1, 6, 6], [2, 5, 2], [2, 6, 7], [2, 8, 12], [2, 9, 14], [3, 5, 3], [3, 6, 8], [4, 5, 4], [4, 6, 9], [4, 7, 10], [7, 5, 11], [8, 5, 13], [9, 6, 15], [10, 6, 17], [11, 5, 19]]
  splits: [[0, 5, 11], [0, 6, 10], [2, 5, 8], [2, 6, 9], [4, 5, 7]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.769967496816289, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9958234945077544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7343268198568071, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0189417016039441, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5952929205547517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.94364245269969, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7175209454021786, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0394143971686085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8145499108305523, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5311348256929431, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.769967496816289, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9958234945077544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.782242494865092, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0682466988512449, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5952929205547517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.94364245269969, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.713076261319546, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0394143971686085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7640886466821142, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5311348256929431, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.4952731733662734, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.110555660249671, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.545079934934258, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.215792145650285, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2717948174926064, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.8179402241469886, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.29269173772624296, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1102641534556594, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.347071538341096, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8020499404548423, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.7547030581712946, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5769697291207945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.198578066562643, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6498068039342844, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5952929205547517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.410986481877872, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7203052712408998, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7731699923806945, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7640886466821142, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5311348256929431, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.076753797436555, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1661515825027089, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.590472239903045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6498068039342844, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.999930039721192, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5849898009193906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4443837426000857, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4913232981541111, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0187097328731736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5311348256929431, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.769967496816289, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9958234945077544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.677781685558409, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0189417016039441, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5162275365843336, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.94364245269969, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7175209454021786, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0394143971686085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8145499108305523, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.13683641343920416, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.933784177656778, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5769697291207945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3561385464040603, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0726096100615046, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8709335094732653, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.31559747419296, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9211834568294538, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0412429694031065, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7640886466821142, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1038024505340677, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.662663044750453, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.778050436292744, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8237417625951642, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8206426995091025, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.1771872830828265, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7215903559504577, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.29269173772624296, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1881084017536683, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7242366190075192, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0784577792718544, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.9665933608258666, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9958234945077544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5205462301815869, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.349209528267815, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.6938198941850233, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.519070288387028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8427503780563322, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5829659102252767, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7640886466821142, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.11801490872588843, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.8385876623128135, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9958234945077544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.37788466148868927, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0189417016039441, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5952929205547517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.94364245269969, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7175209454021786, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0394143971686085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.13422356862221324, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6331867946256384, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.769967496816289, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8076864567258732, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.198578066562643, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9688811225052704, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.647049790905593, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.256921941616592, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6573731062689665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0394143971686085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8952453204444022, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5311348256929431, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.051514526851255, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7125484588696196, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8237417625951642, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4074148544699314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2717948174926064, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.555552511443474, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5274685583835579, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1881084017536683, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.836412776249974, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2182796383813743, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.573773091344718, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6750305013021917, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7504003656428084, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5750509684177156, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5680002562179434, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.472064948554429, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.19218493706422046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2813717415230215, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5606074474012035, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5311348256929431, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.5189992466028133, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9958234945077544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5451297193884974, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.74491040877585, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.546175269022208, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.646563842721633, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6772622567174269, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1459852200163647, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.080649146639575, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5354487746114222, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.854887251052581, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5769697291207945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3561385464040603, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6498068039342844, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.248819745734828, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.9412069166761605, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.652932307114349, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2813717415230215, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.48343587931610266, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5311348256929431, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.786473343440439, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5860189344708924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8610354782714129, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7524028256602951, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9113814772275175, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.94364245269969, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7426788175230441, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2813717415230215, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5360973314281932, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14835096622532995, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.5639198370326324, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5860189344708924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.590472239903045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.767870553473106, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9113814772275175, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.716865434072161, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11421180460684105, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2813717415230215, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2649452651986273, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.46377062107460054, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.321859422789006, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6223494597619994, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.198578066562643, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9315302987354636, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.654045621352247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5849898009193906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5556516979197106, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8233836298263792, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5538053839042765, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.517573561439685, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.662663044750453, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.110555660249671, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.590472239903045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.215792145650285, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2717948174926064, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.8179402241469886, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.07842512596502135, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1881084017536683, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0187097328731736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7175283510937235, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.5189992466028133, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8150185633309555, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5451297193884974, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0189417016039441, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1376913053880195, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.3758142638095077, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4011569991823263, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2935977887457863, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7242366190075192, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2390106641003264, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.303492246044771, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.321712131286196, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.503134385263935, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2770674309878551, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5680002562179434, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.105737053603756, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6406282004353159, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2331074710592533, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7640886466821142, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.17845791556249158, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.265775916102345, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1661515825027089, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.590472239903045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5750509684177156, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9113814772275175, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5849898009193906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.818136004004721, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4913232981541111, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5606074474012035, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5311348256929431, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.573773091344718, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.36886686733395824, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7504003656428084, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1732024010903712, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5373602440523766, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.410986481877872, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2746343554146307, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4913232981541111, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7640886466821142, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1586037948469952, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.9665933608258666, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.10124948420040153, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.861625445731885, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5283225076109919, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.85211464363503, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.738887927423133, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5556516979197106, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9311873160713132, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7640886466821142, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.11801490872588843, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.9665933608258666, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5493172915083002, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7822657328548148, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.349209528267815, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.6938198941850233, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.519070288387028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8305817271589645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5829659102252767, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7640886466821142, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.296175682220993, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.769967496816289, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3226107548762633, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.198578066562643, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2770674309878551, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.814480370679743, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.105737053603756, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6406282004353159, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9311873160713132, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7640886466821142, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.517573561439685, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.573773091344718, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5860189344708924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3561385464040603, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0726096100615046, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.35533842706234, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.94364245269969, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8508302113622939, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0394143971686085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7640886466821142, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5311348256929431, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.529633243925168, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1935532638596944, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2634744604367842, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0189417016039441, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9113814772275175, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5849898009193906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4443837426000857, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2813717415230215, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0187097328731736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7175283510937235, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.128943368679989, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1661515825027089, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.590472239903045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9253295699934307, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9113814772275175, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.614142151295204, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4443837426000857, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4913232981541111, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0187097328731736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.314220532762968, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.662663044750453, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.110555660249671, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8237417625951642, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.215792145650285, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2717948174926064, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.8179402241469886, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.29269173772624296, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1881084017536683, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.03622034110166927, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7175283510937235, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.627803039743051, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9958234945077544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7770480293470712, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5615408992147071, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.680630437723528, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.1684888127547266, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9668931301121724, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2813717415230215, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.05995939448617693, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5311348256929431, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.5639198370326324, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1935532638596944, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.198578066562643, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1090100566053733, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5952929205547517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.94364245269969, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4443837426000857, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2813717415230215, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8952453204444022, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7175283510937235, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.337135582582573, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5769697291207945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9253869389587117, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6374024618904695, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.71021409564919, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.28540853415156, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5621949748901058, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1652649572875364, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8952453204444022, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5311348256929431, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.5189992466028133, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9900415538617241, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.590472239903045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8573524919059903, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0525529116975747, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.94364245269969, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3495826044905179, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.062858412899909, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7242366190075192, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5354487746114222, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.078785432654426, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9958234945077544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5451297193884974, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9414401277053748, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.9172796600223547, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.368846452890947, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5157774537046487, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2935977887457863, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5606074474012035, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5311348256929431, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.5639198370326324, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4674077184609643, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.590472239903045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0189417016039441, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.552582042799726, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.94364245269969, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4443837426000857, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4294030313288086, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7653265223502073, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5184404554300778, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.321859422789006, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5470339300188611, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.198578066562643, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9222578027231052, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5680002562179434, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.4979935455422675, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5556516979197106, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1652649572875364, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5553643081179884, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.517573561439685, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.9239302850636157, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9958234945077544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7043753891441478, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.770947327204112, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5680002562179434, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.302934223237626, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5157774537046487, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2935977887457863, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7242366190075192, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8486508664490973, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.854887251052581, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9316344622388864, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.590472239903045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6498068039342844, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9113814772275175, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.328329325730098, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4443837426000857, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1134159883334291, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0187097328731736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5311348256929431, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.573773091344718, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6022620179562626, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.590472239903045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0189417016039441, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9113814772275175, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4691455623844103, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3603111035155862, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2545066302581268, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.43096526080227404, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5311348256929431, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.128943368679989, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5769697291207945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.198578066562643, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.41183694903508, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9113814772275175, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.662536425297015, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4443837426000857, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4913232981541111, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.011356038034739, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5311348256929431, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.5639198370326324, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1935532638596944, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.590472239903045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5615408992147071, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9113814772275175, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.94364245269969, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4443837426000857, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2813717415230215, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0187097328731736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7175283510937235, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.969827134203191, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5860189344708924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6818599305521627, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7524028256602951, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9113814772275175, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.94364245269969, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.04675977059286596, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4913232981541111, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0187097328731736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5311348256929431, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.004400127528303, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5769697291207945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.198578066562643, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1090100566053733, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5952929205547517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.191029873049033, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7203052712408998, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1652649572875364, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8952453204444022, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5912943339238856, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.512614662911278, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8905973452288866, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.198578066562643, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1090100566053733, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5952929205547517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.4979935455422675, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7203052712408998, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1652649572875364, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8952453204444022, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.27475096676511224, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.128943368679989, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.4229757337023115, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5205462301815869, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.65172226144538, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.6938198941850233, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.8169530994602456, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4443837426000857, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4913232981541111, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7640886466821142, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0033582426249223, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.7892136550896285, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.36886686733395824, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7504003656428084, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.316260656222124, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5680002562179434, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9286678819435386, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2299687505975725, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6472120871313107, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5844472908103282, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5311348256929431, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2165891912450197, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5769697291207945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3561385464040603, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2770674309878551, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.2436334912125346, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.28540853415156, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.494951385985005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4913232981541111, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8952453204444022, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5311348256929431, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.573773091344718, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9958234945077544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.5075770852069423, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5750509684177156, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5680002562179434, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.472064948554429, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7203052712408998, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.051595888662876, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5606074474012035, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5311348256929431, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.185346871925262, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5470339300188611, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.198578066562643, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5283225076109919, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.0370191876236765, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.524974088685224, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3309172354362037, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9311873160713132, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3465825618697398, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.517573561439685, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.5639198370326324, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.141233882496873, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.590472239903045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5615408992147071, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5680002562179434, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.302934223237626, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5964470881633976, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.027826996216171, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3834977504578294, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8486508664490973, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.573773091344718, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.36886686733395824, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3561385464040603, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5750509684177156, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.398141314294369, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.410986481877872, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7203052712408998, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0549668363939713, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.13025822151401645, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4482525617296174, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.5639198370326324, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5860189344708924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.590472239903045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5615408992147071, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9113814772275175, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.94364245269969, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.22415060087245237, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2813717415230215, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5360973314281932, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7175283510937235, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.321859422789006, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.37584070116859436, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.590472239903045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0189417016039441, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9113814772275175, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1843417017818898, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5556516979197106, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9311873160713132, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7640886466821142, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.517573561439685, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.128943368679989, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9958234945077544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7805593363328298, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8573524919059903, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.1529392654249593, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.368846452890947, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.678322959731344, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6817734284914361, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7242366190075192, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5354487746114222, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.4250865148675045, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8762066374824572, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3561385464040603, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0189417016039441, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.35533842706234, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.94364245269969, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4443837426000857, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4913232981541111, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7640886466821142, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.25167756425974797, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.769967496816289, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.760684121928124, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7343268198568071, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7429514475389558, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.426543030958329, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.8179402241469886, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.29269173772624296, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1137104027714408, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8157131951401212, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5311348256929431, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.128943368679989, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1661515825027089, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7343268198568071, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6498068039342844, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9637804601789388, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5849898009193906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6573731062689665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4913232981541111, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0187097328731736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5311348256929431, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.9315279203329525, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1278382023949846, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.198578066562643, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5283225076109919, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5952929205547517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.104956067781052, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5556516979197106, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9311873160713132, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7640886466821142, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6057091703370485, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.573773091344718, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.778050436292744, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.554113616343507, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0189417016039441, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9113814772275175, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.94364245269969, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2436086244549961, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0394143971686085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6791913096804227, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5311348256929431, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.86153202859159, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5470339300188611, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.590472239903045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6498068039342844, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5680002562179434, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5849898009193906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5556516979197106, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9311873160713132, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0187097328731736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.517573561439685, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.573773091344718, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9616158792344345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.640860407018456, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0726096100615046, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5680002562179434, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.105737053603756, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2493614321295547, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9311873160713132, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.818672530474916, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9689190286996587, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.9665933608258666, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9958234945077544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.608586206948502, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1878444566963418, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.6938198941850233, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.920529323076516, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8305817271589645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5829659102252767, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9161145535573494, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.38716877621581425, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.8136109209293227, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.115028692908553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.554113616343507, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8084601455838294, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8709335094732653, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.140485602797027, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6406282004353159, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.008599236909147878, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9058354248010896, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4685901258482719, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.5639198370326324, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9706722490684636, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5308959660505217, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5615408992147071, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9113814772275175, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.94364245269969, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.46594609615610405, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2813717415230215, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0187097328731736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7175283510937235, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.321859422789006, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5470339300188611, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.198578066562643, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5283225076109919, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6944523337529842, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.524974088685224, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8142740373937475, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.741934801708073, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7640886466821142, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.517573561439685, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.4432771647845923, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9958234945077544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7343268198568071, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0189417016039441, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6615876444610604, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.94364245269969, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7175209454021786, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4906431360074477, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8145499108305523, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5311348256929431, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.7547030581712946, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5769697291207945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.198578066562643, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6498068039342844, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.036932668724122, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.9774234628049667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6626359505839512, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4913232981541111, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4510545416827099, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6057091703370485, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.7126874934841605, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.110555660249671, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.590472239903045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13453035471660413, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2717948174926064, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.881362865303783, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.29269173772624296, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1881084017536683, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5360973314281932, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.31206692189861795, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.5639198370326324, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5860189344708924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.590472239903045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0189417016039441, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9113814772275175, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.94364245269969, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4443837426000857, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8784742624219499, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2578941255413776, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7175283510937235, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.7547030581712946, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5769697291207945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.198578066562643, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6498068039342844, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5952929205547517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.048381929479081, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7203052712408998, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4913232981541111, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7640886466821142, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5311348256929431, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.9665933608258666, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5860189344708924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6227312683783792, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.349209528267815, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5640599646132576, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.94364245269969, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11421180460684105, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5829659102252767, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7640886466821142, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.25987794391817387, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5085767113226574, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5769697291207945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1490981241232996, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6498068039342844, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.2436334912125346, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.410986481877872, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7203052712408998, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4913232981541111, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.306448148894002, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.20974443726144687, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.5639198370326324, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1935532638596944, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.035637091335168014, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0189417016039441, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9113814772275175, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.94364245269969, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.42745772847545094, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2813717415230215, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.181011065808946, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.001555351963258178, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.321859422789006, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5470339300188611, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.590472239903045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5283225076109919, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5680002562179434, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5849898009193906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5556516979197106, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4913232981541111, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2595533513407454, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3289325479273586, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.4623604735828595, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.141233882496873, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.100438905979885, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1090100566053733, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.690394096057283, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.302934223237626, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.15811691240840797, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1652649572875364, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8952453204444022, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6057091703370485, enabled: true}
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
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.7327866660387343, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5105513261551011, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3817066674919514, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8573524919059903, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.1529392654249593, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.368846452890947, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5556516979197106, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3330528569529817, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7242366190075192, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.517573561439685, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.9348761981049907, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5470339300188611, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3561385464040603, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6498068039342844, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.646397862636226, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.959730065065173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3244873776764745, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4913232981541111, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4267133014570939, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5311348256929431, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.573773091344718, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9831720867742748, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7533083924704056, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0726096100615046, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3687621443887108, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.524974088685224, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2493614321295547, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.471923238258551, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.47929460502384946, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.11801490872588843, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.573773091344718, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5769697291207945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3561385464040603, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0189417016039441, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3504229476493106, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.94364245269969, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9434763224606351, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0394143971686085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.024508107868909668, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5311348256929431, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.5639198370326324, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9958234945077544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7343268198568071, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0189417016039441, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9113814772275175, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.94364245269969, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4443837426000857, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9464471708154011, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0187097328731736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7175283510937235, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.662663044750453, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.110555660249671, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8237417625951642, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.215792145650285, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2717948174926064, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.8179402241469886, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.29269173772624296, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.38849960404926254, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7242366190075192, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7175283510937235, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.769967496816289, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5860189344708924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.590472239903045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7524028256602951, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9113814772275175, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.94364245269969, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11421180460684105, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9311873160713132, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5360973314281932, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14835096622532995, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.5639198370326324, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5860189344708924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.590472239903045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5615408992147071, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9113814772275175, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.9809427185314794, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4156628304511265, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2813717415230215, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0187097328731736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7175283510937235, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.4623604735828595, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.141233882496873, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1887942129615943, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7090568345434771, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1763267830871977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.213974173639333, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4440017724188339, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0394143971686085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3834977504578294, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8441806904689986, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2948186506413881, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4323362102142096, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3879301591543887, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.414233452244504, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5680002562179434, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.524974088685224, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1967490741629332, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.729125361089631, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3834977504578294, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8054969627933259, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.933784177656778, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.21772267537819684, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.198578066562643, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.231189975429052, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.35533842706234, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.648426658765816, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5556516979197106, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4913232981541111, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5375430873648317, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.25167756425974797, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.573773091344718, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3861413859447691, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7533083924704056, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0726096100615046, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5680002562179434, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.524974088685224, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4443837426000857, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.471923238258551, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7949360735881714, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3193623193071799, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.5639198370326324, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0039806104951094, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.590472239903045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5615408992147071, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9113814772275175, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.519070288387028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8305817271589645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2813717415230215, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7640886466821142, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7175283510937235, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.321859422789006, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.778050436292744, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.554113616343507, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2535876636201564, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5680002562179434, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.94364245269969, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5556516979197106, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9311873160713132, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.347071538341096, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6331867946256384, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.09673626130159, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1661515825027089, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.590472239903045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5615408992147071, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2641443673550117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5849898009193906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4443837426000857, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.347618068472304, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8822794025212166, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5311348256929431, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -5.133355081849066, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5769697291207945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3600572482774864, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2770674309878551, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.430237662502896, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.109885907110712, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5621949748901058, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0288794270742734, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8952453204444022, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5311348256929431, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.5660663871579024, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6170657372326449, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6062101802030173, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4020945811586936, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5952929205547517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.538652140390154, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5621949748901058, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1652649572875364, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.41662183363586186, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9576624580891118, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.5639198370326324, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1935532638596944, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.590472239903045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0189417016039441, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.55223854668391, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.94364245269969, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.20337099575266054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2813717415230215, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2578941255413776, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7175283510937235, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.5639198370326324, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5860189344708924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.198578066562643, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4358169265630818, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9113814772275175, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.270644353397262, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4443837426000857, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1652649572875364, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5791995102106606, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08856891083677088, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.321859422789006, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5470339300188611, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.198578066562643, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5283225076109919, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4632626950916237, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.28540853415156, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5621949748901058, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.43205243272977634, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7640886466821142, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.41298586311837193, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.005221812642694, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5518799235020888, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8237417625951642, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.215792145650285, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2717948174926064, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.8179402241469886, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.13782617464606872, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1881084017536683, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7242366190075192, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7175283510937235, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.769967496816289, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.778050436292744, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3727197865018367, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.13640822433717004, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1376913053880195, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.94364245269969, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4011569991823263, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7797220368909072, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.347071538341096, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6331867946256384, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.5639198370326324, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1935532638596944, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.590472239903045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0189417016039441, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9113814772275175, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.94364245269969, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4443837426000857, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2813717415230215, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2578941255413776, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8737275926912078, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3516252140397298, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9958234945077544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7758471479352036, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1090100566053733, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5834966309675886, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.4979935455422675, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8305817271589645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7653329512801088, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8952453204444022, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6057091703370485, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 17
    created: 0
    members: [9900, 9901, 9902, 9903, 9904, 9905, 9906, 9907, 9908, 9909, 9910, 9911, 9912, 9913, 9914, 9915, 9916, 9917, 9918, 9919, 9920, 9921, 9922, 9923, 9924, 9925, 9926, 9927, 9928, 9929, 9930, 9931, 9932, 9933, 9934, 9935, 9936, 9937, 9938, 9939, 9940, 9941, 9942, 9943, 9944, 9945, 9946, 9947, 9948, 9949, 9950, 9951, 9952, 9953, 9954, 9955, 9956, 9957, 9958, 9959, 9960, 9961, 9962, 9963, 9964, 9965, 9966, 9967, 9968, 9969, 9970, 9971, 9972, 9973, 9974, 9975, 9976, 9977, 9978, 9979, 9980, 9981, 9982, 9983, 9984, 9985, 9986, 9987, 9988, 9989, 9990, 9991, 9992, 9993, 9994, 9995, 9996, 9997, 9998, 9999]
    representative:
      id: 9871
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -3.3204310010221043, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.5769697291207945, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.554113616343507, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.0189417016039441, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 3.2436334912125346, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -4.004420233317134, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.2514789831438857, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.6334830051631242, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.347071538341096, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.7964327870013636, enabled: true}
champion:
  fitness: 10
  generation: 17
  genome:
    id: 1742
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.20101265313598116, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1902487096413263, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7528617950201233, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7246694395234736, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2982778474804557, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.512473807082782, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4835912610625317, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.47826289564312674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.06120984336425955, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13342744785252858, enabled: true}
history:
  - [0, 0.002892196321344399, 4.1342005596997805e-05, 0.00031203297817077887, 0, 73, 1, 6, 10, 0]
  - [1, 2.396931331794527, 0.024020829117296225, 0.23848670204593417, 0, 186, 1, 6, 10, 0]
  - [2, 2.396931331794527, 0.03626112370288916, 0.2530267381841672, 0, 200, 1, 6, 10, 0]
  - [3, 2.396931331794527, 0.025986183032298334, 0.23911200742848282, 0, 300, 1, 6, 10, 0]
  - [4, 5.660044051423897, 0.08639575154558894, 0.611267270811841, 0, 490, 1, 6, 10, 0]
  - [5, 5.660044051423897, 0.13655184604253934, 0.7976354945459355, 0, 500, 1, 6, 10, 0]
  - [6, 5.660044051423897, 0.08531229471651569, 0.6106224401761334, 0, 600, 1, 6, 10, 0]
  - [7, 6.392476169080718, 0.16130836176622718, 0.9112650149005097, 0, 738, 1, 6, 10, 0]
  - [8, 7.284905353066784, 0.2300661059660225, 1.1176922081244296, 0, 880, 1, 6, 10, 0]
  - [9, 7.284905353066784, 0.16826338647999264, 0.9035524120956571, 0, 900, 1, 6, 10, 0]
  - [10, 7.867037807467217, 0.18392920047172484, 1.0767627396420985, 0, 1081, 1, 6, 10, 0]
  - [11, 7.867037807467217, 0.13350046617901357, 0.857441832426254, 0, 1100, 1, 6, 10.01, 0.01]
  - [12, 7.867037807467217, 0.10761398608046982, 0.798206462781607, 0, 1200, 1, 6, 10.01, 0.01]
  - [13, 7.867037807467217, 0.14975874243328527, 0.9342996371245129, 0, 1300, 1, 6, 10, 0]
  - [14, 7.867037807467217, 0.14556755143887823, 0.8226464395450706, 0, 1400, 1, 6, 10, 0]
  - [15, 9.194892883871905, 0.33232236947823024, 1.3300461962133818, 0, 1580, 1, 6, 10, 0]
  - [16, 9.500123784803835, 0.3848102308252654, 1.5115194607541318, 0, 1671, 1, 6, 10, 0]
  - [17, 10, 0.4135550219913181, 1.4851679849071546, 0, 1742, 1, 6, 10.01, 0.01]
  - [18, 10, 0.4413275314087263, 1.4038427476647428, 0, 1800, 1, 6, 10, 0]
  - [19, 10, 0.3268165983094302, 1.1924101226618697, 0, 1900, 1, 6, 10.01, 0.01]
  - [20, 10, 0.4640295221978908, 1.4364344297085692, 0, 2000, 1, 6, 10, 0]
  - [21, 10, 0.40639707951284476, 1.3966790434622203, 0, 2100, 2, 6, 10, 0]
  - [22, 10, 0.45019063130972325, 1.2228476850136534, 0, 2200, 1, 6, 10, 0]
  - [23, 10, 0.5570154839636862, 1.587570786919098, 0, 2300, 1, 6, 10, 0]
  - [24, 10, 0.6888940828689536, 1.656824838993612, 0, 2400, 1, 6, 10, 0]
  - [25, 10, 0.5063806423579426, 1.6189815829720657, 0, 2500, 1, 6, 10, 0]
  - [26, 10, 0.47226407328834596, 1.318402211392198, 0, 2600, 1, 6, 10, 0]
  - [27, 10, 0.8021656818445966, 2.1286543070500947, 0, 2700, 1, 6, 10, 0]
  - [28, 10, 0.9355100751757077, 2.0868873312727456, 0, 2800, 1, 6, 10, 0]
  - [29, 10, 0.853354551118224, 2.02441625317974, 0, 2900, 1, 6, 10, 0]
  - [30, 10, 1.0140346259889357, 2.2943343967281145, 0, 3000, 1, 6, 10, 0]
  - [31, 10, 0.789197033878239, 1.8412127357935295, 0, 3100, 1, 6, 10, 0]
  - [32, 10, 0.5721154968109424, 1.6265963305647524, 0, 3200, 1, 6, 10, 0]
  - [33, 10, 0.5496162676680563, 1.6132671239720449, 0, 3300, 1, 6, 10, 0]
  - [34, 10, 0.8206311667399688, 2.008677438757526, 0, 3400, 1, 6, 10, 0]
  - [35, 10, 0.730955627924657, 1.892157650544937, 0, 3500, 1, 6, 10.01, 0.01]
  - [36, 10, 0.6821286866880323, 1.7450017193133842, 0, 3600, 1, 6, 10, 0]
  - [37, 10, 0.824475235638578, 2.254248690079303, 0, 3700, 1, 6, 10, 0]
  - [38, 10, 0.7390236964215705, 2.0974233437030496, 0, 3800, 2, 6, 10, 0]
  - [39, 10, 0.7242854113873289, 1.721139527592877, 0, 3900, 1, 6, 10, 0]
  - [40, 10, 0.6056119377975313, 1.7540290826580085, 0, 4000, 1, 6, 10, 0]
  - [41, 10, 0.3961695139570612, 1.2532892091764356, 0, 4100, 1, 6, 10, 0]
  - [42, 10, 0.48927388665735166, 1.427432531898873, 0, 4200, 1, 6, 10, 0]
  - [43, 10, 0.7364818629936696, 2.00358456242407, 0, 4300, 1, 6, 10, 0]
  - [44, 10, 0.5439530134626355, 1.5372763706934487, 0, 4400, 2, 6, 10.01, 0.01]
  - [45, 10, 0.5764630433437996, 1.7736176615020827, 0, 4500, 1, 6, 10, 0]
  - [46, 10, 0.5936089232108064, 1.7513660135192126, 0, 4600, 1, 6, 10, 0]
  - [47, 10, 0.5298776701083238, 1.467630509349157, 0, 4700, 1, 6, 10, 0]
  - [48, 10, 0.5770303407411904, 1.689595497060694, 0, 4800, 1, 6, 10.01, 0.01]
  - [49, 10, 0.5085715711299365, 1.4365202450967027, 0, 4900, 2, 6, 10, 0]
  - [50, 10, 0.6280650779469849, 1.7427768258889258, 0, 5000, 1, 6, 10.01, 0.01]
  - [51, 10, 0.8295383919134381, 2.027067065191501, 0, 5100, 2, 6, 10, 0]
  - [52, 10, 0.5374971310197946, 1.4763709842372985, 0, 5200, 1, 6, 10, 0]
  - [53, 10, 0.7126343153778469, 1.8513069446862886, 0, 5300, 1, 6, 10, 0]
  - [54, 10, 0.8607580444978798, 1.8732800287616145, 0, 5400, 1, 6, 10, 0]
  - [55, 10, 0.6972786013697196, 1.7682810925225236, 0, 5500, 1, 6, 10, 0]
  - [56, 10, 0.713815488149419, 1.6675252887659677, 0, 5600, 2, 6, 10, 0]
  - [57, 10, 0.741344012734761, 1.8492539122934855, 0, 5700, 1, 6, 10, 0]
  - [58, 10, 0.669090259661814, 1.649676620155187, 0, 5800, 3, 6, 10, 0]
  - [59, 10, 0.7434599824656029, 1.6479180328424652, 0, 5900, 2, 6, 10, 0]
  - [60, 10, 0.7867076253671508, 1.9462716383345589, 0, 6000, 1, 6, 10, 0]
  - [61, 10, 0.6944462967678657, 1.7345111101384858, 0, 6100, 1, 6, 10, 0]
  - [62, 10, 0.9199768280452487, 2.0412349456521235, 0, 6200, 1, 6, 10, 0]
  - [63, 10, 0.6872958445418026, 1.6661658848293852, 0, 6300, 1, 6, 10.01, 0.01]
  - [64, 10, 0.6244752119511303, 1.5594283980865444, 0, 6400, 2, 6, 10, 0]
  - [65, 10, 0.8068841184484807, 1.9121438647719933, 0, 6500, 1, 6, 10, 0]
  - [66, 10, 0.575723244576054, 1.6512893188868365, 0, 6600, 1, 6, 10, 0]
  - [67, 10, 0.5089420294452114, 1.3738261909986544, 0, 6700, 2, 6, 10, 0]
  - [68, 10, 0.6279316570567799, 1.5936296863407078, 0, 6800, 1, 6, 10, 0]
  - [69, 10, 0.775832058748753, 1.8021394241970985, 0, 6900, 1, 6, 10, 0]
  - [70, 10, 0.9915924845192521, 2.293586215641749, 0, 7000, 1, 6, 10, 0]
  - [71, 10, 1.3454852828865982, 2.5880352695111726, 0, 7100, 1, 6, 10, 0]
  - [72, 10, 0.98752975629904, 2.2704474600389912, 0, 7200, 1, 6, 10, 0]
  - [73, 10, 1.121688046627487, 2.570222351928656, 0, 7300, 2, 6, 10, 0]
  - [74, 10, 0.7427207479922245, 1.9334228439816767, 0, 7400, 2, 6, 10, 0]
  - [75, 10, 1.0302682785017914, 2.161742595680427, 0, 7500, 2, 6, 10, 0]
  - [76, 10, 1.0738082910585967, 2.3103498823136093, 0, 7600, 1, 6, 10, 0]
  - [77, 10, 1.503737321706553, 2.783372551105092, 0, 7700, 1, 6, 10, 0]
  - [78, 10, 1.4663603287109799, 2.586522185337383, 0, 7800, 2, 6, 10, 0]
  - [79, 10, 1.5881662848543057, 2.664960551708187, 0, 7900, 2, 6, 10, 0]
  - [80, 10, 1.34798350914619, 2.736228713864724, 0, 8000, 3, 6, 10, 0]
  - [81, 10, 1.4315147149165623, 3.0960629528201937, 0, 8100, 2, 6, 10, 0]
  - [82, 10, 0.9780943659926639, 2.2487378515978618, 0, 8200, 2, 6, 10, 0]
  - [83, 10, 1.2433133644994168, 2.7402479689379713, 0, 8300, 1, 6, 10, 0]
  - [84, 10, 1.424920284252845, 2.7918475284417466, 0, 8400, 1, 6, 10, 0]
  - [85, 10, 1.600421168818818, 2.793931735350454, 0, 8500, 1, 6, 10, 0]
  - [86, 10, 1.7675809469720916, 2.8691507674019636, 0, 8600, 1, 6, 10, 0]
  - [87, 10, 0.9290510465427638, 2.100260259532362, 0, 8700, 1, 6, 10, 0]
  - [88, 10, 1.7431101378850458, 3.0861455019756914, 0, 8800, 1, 6, 10, 0]
  - [89, 10, 1.4653230023758708, 2.63637415860522, 0, 8900, 1, 6, 10, 0]
  - [90, 10, 1.7338049904933406, 3.1748106770453415, 0, 9000, 1, 6, 10, 0]
  - [91, 10, 1.8165526513396808, 3.157020237989164, 0, 9100, 1, 6, 10, 0]
  - [92, 10, 1.5635710456412288, 3.051916801636795, 0, 9200, 1, 6, 10, 0]
  - [93, 10, 1.530686519311806, 2.7748787426015524, 0, 9300, 1, 6, 10, 0]
  - [94, 10, 1.5222788599804737, 2.8435212809751347, 0, 9400, 1, 6, 10, 0]
  - [95, 10, 1.752024609016639, 2.9432935150625417, 0, 9500, 1, 6, 10, 0]
  - [96, 10, 1.5546169512919779, 2.675586207817396, 0, 9600, 2, 6, 10, 0]
  - [97, 10, 2.0655923663429823, 3.099055935167772, 0, 9700, 1, 6, 10, 0]
  - [98, 10, 1.7541630400339614, 2.907251021113719, 0, 9800, 1, 6, 10, 0]
# checksum fnv1a64 fccd9185eda88088
