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

rng: 8249716259127158806 17787749344912200871 2445583296057856608 13697632171860699929 5496181916263468449 17883809198701936918 11597486787932187941 3196030345519239563 417693793685425420 8087346824677816118 14334630971375445553 3706888897927312839 18306373665657517533 2959912183901706226 2856974218642763865 11669136770293976402 366015883502539244 1051808469149464720 7975114203449380596 9143799505381030986 10483052377918236455 11496514995758136706 1938259621124725936 4145721967000243290 7482070515154400249 9420561775364927607 9379302459746953650 15423720665934264409 6751795831319121308 1173852959756917616 863717152339576781 1101828772896694494 12079845397825354921 2429775081361628288 7585014254852544917 8055696106115557738 12931001652530301837 6062528246610864331 11154697487363748063 10540999674066056375 14830816700780799116 15959775691663065050 10003557909952920502 13542442624608542810 12055392155827391490 17174344605364081131 6154329068861602917 3997466063040494188 15397786128036471052 3430867379086303259 10382760687864326066 14963116446818531889 18040550907361840028 13371765843876865654 16110557635605944950 1891691868733537765 7867976762527589497 17463405161626732830 2533913025768578984 16244541903229120693 8110764415452407352 1006550944269321891 4984254858584720954 3297983404258366603 10853639517367963350 9624882636682925589 168081813323550590 512876129960256595 15323227756575219757 12028167649353404172 5756111974017370284 15070704892605682315 2177304820777041445 12524076936039729398 602252165320014132 5493069228745775814 6317640816389239644 15096974704353558238 9296276512977745159 12907241865519020996 13988642094008306237 3119543989318057204 12678237151323277451 17692725314172545037 12272039563407948910 9802831800572659857 16582965727861159390 13289188862936549810 11525997829900774386 16577337663145991052 16415076774496011803 11738192643264772173 1786242107241917031 4226763418927217070 7051247851508066682 2443715405320890371 10769014480476942497 5377832480803787030 11395783171686565504 4910474820597187838 16794941172240116098 14358032406124421832 3522946505347079060 472672556916381487 17739778429704803114 780697475828783439 7370675254204507250 2177518783985943133 7290063847708572629 6835033086124097272 6471864089070497481 17703345906718797519 3964606807716865714 13562017666654278101 8466605250460380723 2022834996681101742 5283014627222602692 9697258868852557397 3025425653492483586 17875564228522372334 7912307430093088325 1620129108328643713 9134332759920241370 7281320003055866267 13704036281628232795 1789209045167917931 1961178277339169818 17136826376341134716 2347099024188084635 12124588037132076901 8217748176817026734 9119633534076864135 359435586739567767 509099457012065617 8383421075420269198 805193168860915579 7439130231688303639 6026625478391496413 4421839767267855413 16978930541869804552 13535785096926141817 13136443608740771627 1198599285256781976 10109607952279946622 17706998219832131272 10831037716336116904 4053631755692117807 4375910274526383521 6242354993929518258 6169248674655806800 14610693471850264479 10817503742965225386 3886544211073570133 4995165035980564901 12458295065297110120 10411818441406291851 11559590676700874785 3984931991582499189 13307966912274557000 14025625100718021399 3492541321371319072 176185673758978594 3231276053209929707 15396314072153981845 2694146658827458531 7376402127314501886 8868946874733851111 16846028447452030486 4982934587443655607 1764725628227525299 8069344454197930681 1268460151082202397 1236082321401943948 13371118719422557468 7499524829278354772 753150846603450723 15107866939877368671 4035633857722739564 2657661610193028392 6319990893910993153 422805737829743275 10004500329280878659 15438083242703448701 6775819408062484648 11154237712992023339 15903893025135195730 11844789866966417453 5543098653536420105 1069256727066594750 13491233585986197405 9845190549454857487 18125768061896312902 15276443319701588450 7604397203357970189 9924713528781400659 17807218256749903713 12642650982284011696 6860852565829334853 17845899119753649502 4632448328626000174 4130141606892005947 9436636791748785582 13828082856423156452 8701815766150165713 4285880631290018910 15026679719109324767 1026229301693572100 4509494172994129805 11708606932109983698 17747559082180883479 8754324635177299998 16236409364896312373 15970052019741330187 12412705095288616546 10756766239996142123 16092963572729918971 1121557880374160713 8741110217607718295 3820683362714275623 12244062424486321917 7922768073858183420 13213677625603928995 4692267247194445402 13821575066999851610 11809134922913721821 10073762060922629522 6618256952623867230 8957494073439937214 11837694252519692060 4898262934727680978 16086901964151416660 9281207446551484696 14444404536229232781 4825832039640423019 2224645915409955520 9566680839052616589 10320839071116179429 994018793083683002 18331654636370289683 7362761889505036150 9529805321003334021 4477527646626300761 1083135288298935088 1949431516499501582 11292868966785116046 1913123180733561812 1678637638780597093 1593484233555378342 8747710306606762265 134966776027261372 17390298701694543153 7713077240351031596 2895726804105484760 4082469309377615601 16289314577326544770 10814205560030624268 12951505114061125196 6642432554741364073 5511257939652366892 17859637396138836739 14184919159537613027 921044014058216301 8420461987726413607 1336860090074826981 2767420780277064528 16149078370641438276 1078536765707089215 11472561552151987323 10221828697233226343 9107535576004357473 563185722496240192 6104173133641804530 6557483265623114831 179518367653729100 8656255931552337588 9189531666936320378 17057417480087847429 12264070664911368986 7337891608592322876 9429917667360219995 2600555765768705340 4255711589449557658 533355562403200578 3012350455359982511 14539917338360551192 1993712401818479505 14078885789917008257 11945548613524198106 14380703323043328197 7380198401165904667 6669695915440292775 6847365442173054124 15911030856025713518 3443052323105093798 17809308063758227189 13300010148651350181 10491007973360484848 8392449511311625693 14263969077562811423 12604961825505974933 7843747422561679705 11137567696808820703 638094404068361072 9587649015657129457 17408344442105654745 4389476648080317373 3911610518588626108 7828127153553266711 2230245623675534502 11676126110724454437 11369039524224941031 16444461723377134464 80
next_genome_id: 10100
next_species_id: 107
threshold: 6
innovations:
  next_node: 16
  next_innovation: 34
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 10, 22], [0, 14, 30], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 15, 32], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 13, 28], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 12, 26], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 9, 20], [4, 11, 24], [9, 6, 21], [10, 6, 23], [11, 8, 25], [12, 5, 27], [13, 5, 29], [14, 8, 31], [15, 7, 33]]
  splits: [[0, 6, 10], [0, 8, 14], [1, 7, 15], [2, 5, 13], [3, 5, 12], [4, 6, 9], [4, 8, 11]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.22812970048054837, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.009708204450877111, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4550918080488008, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.20298899109030527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5317968259385886, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.253352689854667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5656385551558722, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3281041146744428, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2493290386380491, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8438629131805524, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2860327391211126, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2582826734311802, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6381631033753223, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6177340096854465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.17285326791819677, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6506705887385948, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9336501482118438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.1017746855799206, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8965367026767151, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5461475445831003, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7859267033105598, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.009708204450877111, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5957606678977291, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.21180640892654046, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.523648556291216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13110691242852526, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5656385551558722, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.46568377872567884, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.150059077160295, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9398305750375754, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09320408186793949, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4143286312049788, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6381631033753223, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6177340096854465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.17217741810399304, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2819795336501303, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5414288958092707, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3644348863863254, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.46790379221209255, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.009708585720181295, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7859267033105598, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3602755111900253, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4550918080488008, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.027123236559311814, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.1029796294971503, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.7358843074956005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1811769948564754, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7549812318570344, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.113487180081455, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9398305750375754, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3178110739260592, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2582826734311802, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6381631033753223, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6177340096854465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.17285326791819677, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2819795336501303, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3018774194183687, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.452639293997668, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.06634662616587828, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5461475445831003, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0795218330643956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.009708204450877111, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2756970238822149, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.02066345915635215, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.458975660911645, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1303110503119316, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5656385551558722, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4669421946785186, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1109563312009301, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7149723216691136, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.08965199747802632, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4741649022605436, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5995035080452367, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6177340096854465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.17285326791819677, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6500532800832491, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9336501482118438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.30875170307779, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.46790379221209255, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5461475445831003, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0795218330643956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5043834114113167, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2865370850020472, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.21180640892654046, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.1976315731334566, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.7358843074956005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5368659056185912, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4669421946785186, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1109563312009301, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8551231086843887, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.745091595325252, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4143286312049788, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6381631033753223, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6177340096854465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.14432346772636545, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2819795336501303, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7410869500015796, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.1017746855799206, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.46790379221209255, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.009708585720181295, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2275572851204566, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6333872829575771, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8620634175505686, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6332186177585741, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1493042560604363, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.7358843074956005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.24819531750249246, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8669241947675852, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3290109105254927, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8441592228223805, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.469294545996802, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6087582202156732, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6381631033753223, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4885507938288962, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1906849477787379, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.45938547710461575, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.966705856250458, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7590081891842668, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3483879355692865, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5904291132955818, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7859267033105598, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.009708204450877111, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.145046271934595, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.027123236559311814, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.689139084246394, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.0560576118617506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5656385551558722, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7549812318570344, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.150059077160295, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3059780520325224, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3178110739260592, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2582826734311802, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6381631033753223, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.0012034613862601518, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.17285326791819677, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2819795336501303, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6618785535434812, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.1017746855799206, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.06634662616587828, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5461475445831003, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7859267033105598, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.009708204450877111, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4550918080488008, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.027123236559311814, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5055818064341677, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.7358843074956005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3216537802187845, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7549812318570344, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.150059077160295, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0021496435220345, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.469294545996802, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2582826734311802, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3471045248046168, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6177340096854465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.17285326791819677, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.08763691974388277, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.966705856250458, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7590081891842668, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9676878562385771, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5904291132955818, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.22812970048054837, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5538985663778071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4550918080488008, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.027123236559311814, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5317968259385886, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.253352689854667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5656385551558722, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7549812318570344, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2493290386380491, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5222439042679257, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3178110739260592, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4638966142314884, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6381631033753223, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6177340096854465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.17285326791819677, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2819795336501303, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6618785535434812, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.1017746855799206, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8965367026767151, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1767053165158718, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4465578540242685, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6333872829575771, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8620634175505686, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6332186177585741, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1493042560604363, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.7358843074956005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16807315439989923, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.284049959964294, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3290109105254927, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8441592228223805, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.10193025889399587, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5896938103014904, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6381631033753223, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8750215447847067, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1906849477787379, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.31644207451793005, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.966705856250458, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7590081891842668, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8529694447693545, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5781843749895005, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7859267033105598, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.009708204450877111, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4550918080488008, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22873153181200695, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.689139084246394, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.977597005578403, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5656385551558722, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.284049959964294, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3290109105254927, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9398305750375754, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.015426287778926018, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2582826734311802, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6381631033753223, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6177340096854465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.17285326791819677, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.31644207451793005, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6618785535434812, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5768900662168523, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3483879355692865, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5361580173010518, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7859267033105598, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2665787851025397, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7237101991604666, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5605569981831449, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.689139084246394, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.7358843074956005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5656385551558722, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7549812318570344, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4402534920373227, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9398305750375754, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2860327391211126, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2582826734311802, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6381631033753223, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8036016733427892, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.17285326791819677, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2819795336501303, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.0996618753975218, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.1017746855799206, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8965367026767151, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5461475445831003, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.22812970048054837, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06718224715419122, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8620634175505686, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3639925079946213, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1493042560604363, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.253352689854667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3216537802187845, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.284049959964294, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0160036233269327, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8438629131805524, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2860327391211126, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2582826734311802, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6381631033753223, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6177340096854465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1906849477787379, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6506705887385948, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.10850643780611513, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.1017746855799206, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7920448029770563, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5904291132955818, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7859267033105598, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6333872829575771, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8620634175505686, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8727596029299022, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1493042560604363, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.7358843074956005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5656385551558722, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4527424597983, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3290109105254927, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6200579697043855, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.469294545996802, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.46834620516446246, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6381631033753223, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6177340096854465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1906849477787379, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2819795336501303, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.966705856250458, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.1017746855799206, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.06634662616587828, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.025983478903721213, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.22812970048054837, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.009708204450877111, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4550918080488008, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7158731563546773, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8608681299978698, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.253352689854667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.538856338542905, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5492882023563864, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2493290386380491, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.275330322588872, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09320408186793949, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9205887797570615, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5743995901898168, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6177340096854465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.17285326791819677, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6506705887385948, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3364296179464432, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.1017746855799206, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.46790379221209255, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5461475445831003, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2275572851204566, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.518811430047391, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2024586245968446, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5695072670187529, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5022244671657812, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.253352689854667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9036424227742309, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.284049959964294, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2493290386380491, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1326488749878636, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.469294545996802, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2582826734311802, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6381631033753223, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4885507938288962, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6491964262807821, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8665386581132887, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8037063025921922, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.1017746855799206, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3483879355692865, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5461475445831003, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0795218330643956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6592800230008993, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5634258763395108, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.21180640892654046, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.523648556291216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08564247428562682, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.538856338542905, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5728618682625999, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1109563312009301, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8438629131805524, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09320408186793949, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4388619090900958, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9925140777319292, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6177340096854465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.17217741810399304, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6189031266725478, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2557445557485991, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.30875170307779, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.46790379221209255, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.009708585720181295, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.22812970048054837, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.009708204450877111, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4550918080488008, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.20298899109030527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5317968259385886, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.253352689854667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5656385551558722, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3281041146744428, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0639008212868497, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8438629131805524, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2860327391211126, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7255756826298443, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6381631033753223, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4569647140259461, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.17285326791819677, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4046449909599676, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9336501482118438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.896344222862654, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8965367026767151, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5461475445831003, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.22812970048054837, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7766829975499494, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4550918080488008, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.20298899109030527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5317968259385886, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.253352689854667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5656385551558722, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3281041146744428, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2493290386380491, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8438629131805524, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2860327391211126, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2582826734311802, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.13259069907561594, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6177340096854465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06720888133793487, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6506705887385948, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9336501482118438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.1017746855799206, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.22642513308657208, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5282541907325544, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0795218330643956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5810977026077637, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3961429483664515, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8808333990557462, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5317968259385886, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1927174438589808, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.538856338542905, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4669421946785186, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1109563312009301, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8438629131805524, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.639857753597525, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.13273806373266667, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0075045309501438, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.12478711001527615, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.17217741810399304, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.31644207451793005, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.81351371332205, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.214716223527623, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.46790379221209255, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.009708585720181295, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0795218330643956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5043834114113167, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.05569472564311059, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7406600117214286, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.523648556291216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08564247428562682, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4450188859869104, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4264122215493866, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.12960908775092228, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8438629131805524, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.44825129141297, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.160127553792355, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5995035080452367, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6177340096854465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.339374049945932, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5341355713876517, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4863094838489576, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.30875170307779, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.46790379221209255, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.14809459933389765, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7859267033105598, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.13426963997436447, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5072310430020057, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.027123236559311814, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3410749137045277, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08564247428562682, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4879352101085542, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6954672808837303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4842961655214282, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8438629131805524, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3178110739260592, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2582826734311802, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5995035080452367, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8863779886463368, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.724571715077973, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3989696782236298, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6618785535434812, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.1017746855799206, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.46790379221209255, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7149427507257766, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.22812970048054837, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.43507672744663994, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4550918080488008, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5153175047442791, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5317968259385886, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.472074815543087, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.538856338542905, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4669421946785186, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1109563312009301, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8438629131805524, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2860327391211126, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2582826734311802, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5556640566697187, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6177340096854465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.17285326791819677, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6506705887385948, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9336501482118438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.5881600217550376, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1511831162003352, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7672164788195525, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6242100777213432, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06455676737869709, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.05569472564311059, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.21180640892654046, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4369656540710234, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.36042491647830666, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.538856338542905, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4669421946785186, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1109563312009301, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8438629131805524, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09320408186793949, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.13273806373266667, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6381631033753223, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6177340096854465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7752882664888563, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.31644207451793005, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.721456184984928, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.30875170307779, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.32935745817070805, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.009708585720181295, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0795218330643956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5043834114113167, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.05569472564311059, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.21180640892654046, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.988216885968346, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08564247428562682, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.538856338542905, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4669421946785186, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1109563312009301, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8438629131805524, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09320408186793949, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4143286312049788, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5995035080452367, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6177340096854465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.17217741810399304, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6189031266725478, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2708836463496927, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.30875170307779, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.872581823175189, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.009708585720181295, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7859267033105598, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.009708204450877111, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6098293772923513, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9800436921599409, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5317968259385886, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.4295395768155186, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5656385551558722, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3281041146744428, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2493290386380491, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.19327795713149676, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3178110739260592, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2582826734311802, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6381631033753223, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6177340096854465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8618424864027143, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6506705887385948, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9336501482118438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.5922972208468664, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.11815566728852933, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5461475445831003, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0795218330643956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9592513048924112, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.05569472564311059, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9250269798352849, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.523648556291216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08564247428562682, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.17871235254445722, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7549812318570344, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3777563538340885, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9912115021683434, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09320408186793949, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5740425760577089, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2807744628779688, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6177340096854465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6986162897858124, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2819795336501303, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6618785535434812, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.30875170307779, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.06634662616587828, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.14387557640107043, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7859267033105598, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.009708204450877111, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8046440881739239, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.21180640892654046, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.523648556291216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.439476699096952, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7950593976774937, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7349158339729677, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1109563312009301, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8438629131805524, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09320408186793949, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4143286312049788, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6381631033753223, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6177340096854465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.17285326791819677, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2819795336501303, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6618785535434812, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.30875170307779, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.46790379221209255, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.009708585720181295, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.586329827396011, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.009708204450877111, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4550918080488008, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.20298899109030527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5317968259385886, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.108410592274092, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5656385551558722, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.178456020097387, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2493290386380491, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2967793282570683, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2860327391211126, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0060544466386792, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6381631033753223, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6177340096854465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.17285326791819677, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6506705887385948, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9336501482118438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.1017746855799206, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6292848141009293, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5461475445831003, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4745939973742883, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6012029670614373, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.05569472564311059, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6332186177585741, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1493042560604363, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.7358843074956005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4842854202741387, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0309517348804234, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3290109105254927, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9709122772574426, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.469294545996802, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.46834620516446246, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.423201115600936, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6177340096854465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.17217741810399304, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6189031266725478, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7410869500015796, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2754987209798836, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.46790379221209255, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4908708680895628, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2275572851204566, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.44323447557396783, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.05569472564311059, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6332186177585741, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.523648556291216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7776215908069415, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.538856338542905, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8102516741769548, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1109563312009301, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8438629131805524, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09320408186793949, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.46834620516446246, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6381631033753223, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4885507938288962, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.17217741810399304, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6189031266725478, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7410869500015796, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7590081891842668, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8699383246160952, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5255526931276088, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.72567479430165, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5906955648789155, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0988285055694744, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11702892964423614, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.005031762199162529, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37763513205470245, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6165571005803546, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3530324975770758, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7975745759869601, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3383544377421956, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.364295898750469, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16817695497568066, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8100641883239126, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.43633948238329257, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8781652474688073, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5446076534424664, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9374684633950845, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.06165310539874236, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.0301865467662124, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.474635912371292, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2381286141918817, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.12158958453556357, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0988285055694744, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11702892964423614, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9021350319377963, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3410860747914943, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4956468142130158, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3530324975770758, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9361129740760725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.416997283775684, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4150709573430416, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0020400339203173, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8100641883239126, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.43633948238329257, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8781652474688073, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.557199917504667, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.382456775124008, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.19328242375372157, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.115529435890091, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3469267826913438, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6678784229728325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5906955648789155, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.654865149521572, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11702892964423614, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5839822171362402, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37763513205470245, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4956468142130158, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3530324975770758, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.346276585710834, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.416997283775684, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5494883597980063, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16817695497568066, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8100641883239126, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.42288182921884954, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8781652474688073, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.557199917504667, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9374684633950845, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3150926749190894, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.0585973240449267, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9417788036800423, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.72567479430165, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5906955648789155, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0988285055694744, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11702892964423614, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.005031762199162529, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2554693700251256, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6165571005803546, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3530324975770758, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.41136294504346, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.416997283775684, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.364295898750469, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3178856848880989, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8100641883239126, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.43633948238329257, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8781652474688073, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5446076534424664, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9374684633950845, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6638068119301488, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8040996419483613, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.43578359126454613, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.72567479430165, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4551519362644161, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9652183767007818, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11702892964423614, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5839822171362402, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37763513205470245, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.22408614225016205, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3530324975770758, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7975745759869601, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.244897442711975, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4150709573430416, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1640499229250023, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.06861487685406753, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.01832573528798, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8781652474688073, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5643832225855475, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6734162299282918, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.42670961784093525, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.115529435890091, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.474635912371292, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.72567479430165, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.01389964850269143, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.902600218264882, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.037915554553252684, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.35245292267410705, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37763513205470245, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6165571005803546, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3530324975770758, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7975745759869601, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.214600825946461, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7040865171432394, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6373321678643582, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.44723286776283133, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.43633948238329257, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0554067526139834, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.07229763799590438, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9374684633950845, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8255420487504981, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.710442274883816, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7982994242728847, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5481574011093857, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5906955648789155, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.902600218264882, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11702892964423614, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5839822171362402, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37763513205470245, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4956468142130158, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1354097261839422, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7975745759869601, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.237827761504695, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4150709573430416, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6373321678643582, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8100641883239126, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5098165230304075, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2554574637583563, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9833340049162738, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9374684633950845, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.42670961784093525, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.115529435890091, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.24096996430472073, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.461918718749587, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5906955648789155, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0988285055694744, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11702892964423614, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5839822171362402, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37763513205470245, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1701026583712164, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3530324975770758, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7975745759869601, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.416997283775684, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6012431965038079, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.14061994153770432, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8100641883239126, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2948451992977397, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8781652474688073, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.557199917504667, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4675985476360635, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04858526796125545, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.115529435890091, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.47346939767375806, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9893112645633052, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5374763142011109, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.79043221108748, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11577890192979834, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4244332874898212, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37763513205470245, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4956468142130158, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5477578011928979, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7975745759869601, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.416997283775684, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4150709573430416, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16817695497568066, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8100641883239126, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.43633948238329257, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8781652474688073, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.557199917504667, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4675985476360635, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.19328242375372157, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.115529435890091, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2014297359738063, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.72567479430165, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.01389964850269143, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.134304752483998, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.037915554553252684, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6101660784911908, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37763513205470245, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6165571005803546, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9334992550057133, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7975745759869601, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3383544377421956, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.364295898750469, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16817695497568066, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8100641883239126, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9474841310045932, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8781652474688073, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3829443327910214, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9374684633950845, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11691037893082326, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.0301865467662124, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3637602547031172, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.72567479430165, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5906955648789155, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0988285055694744, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11702892964423614, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5839822171362402, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37763513205470245, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5656779248079, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3530324975770758, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2546011609098984, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.416997283775684, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.364295898750469, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.32714885634741725, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8100641883239126, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.612399762111434, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1947584590074993, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.24028365969292276, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9374684633950845, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.06165310539874236, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.115529435890091, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6247023053702915, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2874002719503168, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5906955648789155, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0988285055694744, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11702892964423614, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5201894638603988, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37763513205470245, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4956468142130158, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3530324975770758, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7975745759869601, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.416997283775684, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1919593114037355, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4864678162316395, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8100641883239126, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.43633948238329257, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8781652474688073, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.557199917504667, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9374684633950845, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.42670961784093525, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2024898712552892, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.474635912371292, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5520132473079413, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.01389964850269143, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.902600218264882, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11702892964423614, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.26832337906891035, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37763513205470245, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6165571005803546, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.157790788958584, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7975745759869601, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.416997283775684, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.364295898750469, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6373321678643582, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8100641883239126, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.43633948238329257, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8781652474688073, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9833340049162738, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9374684633950845, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3261162659705472, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2668604016819556, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3637602547031172, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.72567479430165, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5906955648789155, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0988285055694744, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11702892964423614, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5839822171362402, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37763513205470245, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4956468142130158, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3530324975770758, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0344842824549405, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.416997283775684, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1045219899040593, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16817695497568066, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4977441922822663, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.33875397584810973, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8781652474688073, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.557199917504667, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9374684633950845, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.19328242375372157, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.115529435890091, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.47346939767375806, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2381286141918817, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9793986880984227, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.902600218264882, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.037915554553252684, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5839822171362402, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37763513205470245, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.120982566132433, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.415435164568417, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7975745759869601, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6533875921707146, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4150709573430416, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16817695497568066, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8100641883239126, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.13413584106810522, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8674743604424251, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.6991815898828302, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9374684633950845, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.17662840739605667, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.115529435890091, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.47346939767375806, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9419868640726057, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.34451627968822457, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0988285055694744, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11702892964423614, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.21139080113275144, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37763513205470245, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4956468142130158, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.674397181333908, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7975745759869601, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.0733526121351673, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4150709573430416, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16817695497568066, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6041666628122656, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.43633948238329257, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8781652474688073, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3874042128468693, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9374684633950845, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.19328242375372157, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.115529435890091, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.24070367739780396, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9423580009803147, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5906955648789155, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.254910928834752, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11702892964423614, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.005031762199162529, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6097760239320047, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6165571005803546, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3530324975770758, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7975745759869601, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3383544377421956, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.364295898750469, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.08590329386587867, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4910947881674106, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.029154299299703257, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3394027462504878, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5446076534424664, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.216367746279559, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.06165310539874236, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.0301865467662124, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.474635912371292, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2544676704752045, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5906955648789155, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0988285055694744, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11702892964423614, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0766213923871778, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37763513205470245, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4956468142130158, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3720380871701854, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7975745759869601, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.42670672849095137, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1506938998402496, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16817695497568066, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8100641883239126, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.43633948238329257, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.154960852684934, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.557199917504667, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4675985476360635, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.19328242375372157, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.468217251239922, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.47346939767375806, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.30828976068214864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5906955648789155, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.543756947839501, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5771417822482685, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6248314636060106, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8898977896933233, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4956468142130158, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3530324975770758, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7975745759869601, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3383544377421956, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4150709573430416, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16817695497568066, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.264750534868797, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.24510885477201824, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8781652474688073, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5446076534424664, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.35591962965333723, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.06165310539874236, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.0301865467662124, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.474635912371292, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.72567479430165, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5906955648789155, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0988285055694744, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11702892964423614, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.005031762199162529, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37763513205470245, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.43997072715336916, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1675639529191753, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7975745759869601, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8602315848204016, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7698927278363134, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16817695497568066, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8100641883239126, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.43633948238329257, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4613689497757916, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.557199917504667, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4675985476360635, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.802606528713065, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.0733965717545453, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.474635912371292, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1673778712916247, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.31197324691624584, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0988285055694744, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.27539494684976434, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.005031762199162529, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37763513205470245, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6165571005803546, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1437809370734855, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7975745759869601, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3383544377421956, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.005946750364087, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5093941657124651, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8100641883239126, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.43633948238329257, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1435863561616249, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5446076534424664, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9374684633950845, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.06165310539874236, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.1014580062985178, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.474635912371292, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2381286141918817, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.22830389975508614, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0988285055694744, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11702892964423614, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.26321726160208714, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37763513205470245, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.35203885524726586, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7093148409552337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7975745759869601, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.416997283775684, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9112268879332247, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16817695497568066, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8100641883239126, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.43633948238329257, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8781652474688073, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.1033301370662243, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4675985476360635, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.19328242375372157, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.115529435890091, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.47346939767375806, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2381286141918817, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5906955648789155, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5117944328701456, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11702892964423614, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.15607256058496755, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.17253407062228113, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4956468142130158, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3530324975770758, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6178535123200122, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3383544377421956, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4150709573430416, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16817695497568066, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8100641883239126, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.43633948238329257, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8781652474688073, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8581946988078935, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16812690784174467, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7499328849033833, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.115529435890091, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7224911163247207, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.72567479430165, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8672809591674939, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.902600218264882, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.037915554553252684, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3316119495385268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37763513205470245, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6165571005803546, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5972679446608433, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6590728057036308, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1625951584959595, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.364295898750469, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14326935827854537, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.44723286776283133, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7796500878308525, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8674743604424251, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9833340049162738, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9374684633950845, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11691037893082326, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4932712216464279, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3637602547031172, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.72567479430165, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.01389964850269143, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.902600218264882, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6234638143565941, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.005031762199162529, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5249156949920639, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6886271536002715, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3530324975770758, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7303984004168567, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.110896408323982, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.364295898750469, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4391381170677173, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.24702269147532285, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.43633948238329257, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8674743604424251, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.175252030659105, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5433390971973322, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11691037893082326, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.0301865467662124, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.474635912371292, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.72567479430165, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5906955648789155, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0988285055694744, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11702892964423614, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3063664170154152, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37763513205470245, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4956468142130158, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3530324975770758, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7975745759869601, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.416997283775684, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4150709573430416, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16817695497568066, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8100641883239126, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.43633948238329257, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8781652474688073, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5113145416783034, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9374684633950845, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.15497072520325028, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.115529435890091, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.474635912371292, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.238066607970683, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9414552351801091, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.26429989044237, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3763380171928638, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.400194743864461, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7793437112414165, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1891224219959855, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7309801864116783, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.4053788627886927, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1455142721151877, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0483311593344937, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09161290020134477, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5840033906491268, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.45632404935033377, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8230285955823073, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.644284352586484, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.857947213095306, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.802933331439659, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.152209715935255, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7289820986293132, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7837628452243286, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4839034314947588, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.46619353382083606, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5634349124935069, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2689361971721429, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0670408787887187, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26581605274206027, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.8931015454902846, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7483692661962151, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.933979781914753, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.481906260831418, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.43498469265279693, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1755663761511044, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8001072424415555, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5652956936550633, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2623483683414194, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8681678258266685, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.9658026223672866, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.212382254650433, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6108298273542998, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0015207185479857, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9414552351801091, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10588522108589893, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.39508037971295357, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.400194743864461, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2179541647847865, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1891224219959855, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.8931015454902846, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5603355562846974, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1455142721151877, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.481906260831418, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2408729168967665, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.45486247355177, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2083309641469657, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8230285955823073, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.644284352586484, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.889869927909065, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.802933331439659, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.212382254650433, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7289820986293132, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2342329613868372, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9414552351801091, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.49620837099978565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8859871983937143, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2689361971721429, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0670408787887187, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25977074032767744, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.8931015454902846, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.020800709833361464, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4976837871524817, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.481906260831418, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.43498469265279693, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.357052250617037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9228917793485235, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.32570060783266785, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.743364069958176, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.93737127910451, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.9658026223672866, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.212382254650433, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.2520114898174537, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6302188897744385, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9414552351801091, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.26429989044237, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3763380171928638, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.400194743864461, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5799207663736845, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.24313911561024193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.3992483476462363, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.4053788627886927, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1455142721151877, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5973489176580432, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09161290020134477, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9508255164998272, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7884808198277322, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8230285955823073, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7821797835990858, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.8548436453696766, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.3031581243738324, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.953775927616312, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3655199448872493, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.24219330968521935, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9414552351801091, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8380234330143668, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6243991393323387, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2689361971721429, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5210170848597735, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8982821894547632, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.8378160474781193, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2950079795758156, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4976837871524817, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.481906260831418, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.43498469265279693, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.357052250617037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5915903875546771, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5652956936550633, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2623483683414194, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.419361137155279, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.9658026223672866, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.059823845606289665, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.81877097341652, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.37455065210357924, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.39288231741085355, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5565930498293779, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.46894401108267825, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2689361971721429, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.992187569553956, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4827004946903006, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.9129760561316207, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3194996280017024, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3243043735312523, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0483311593344937, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5624846621868802, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5840033906491268, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.09599190699975724, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5976611810495894, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3616720044184851, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.9420554989625036, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.622827781986413, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.152209715935255, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.32849558476866253, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.34932561471949075, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9414552351801091, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8380234330143668, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8859871983937143, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2689361971721429, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5210170848597735, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.579168498477664, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.577988826043841, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8093932238518704, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6321719930423167, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.409531509553608, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09161290020134477, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5840033906491268, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.45632404935033377, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8230285955823073, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5204952531680375, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.857947213095306, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.802933331439659, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.10245697244405627, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7289820986293132, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5014562450511728, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1899612235975157, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8380234330143668, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8859871983937143, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9550389416647989, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0670408787887187, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6467188525191057, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.957325481792599, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7483692661962151, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7799963872456143, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.283498936988365, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3677597037717779, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.357052250617037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5264560553869646, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0525270528165342, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2623483683414194, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8681678258266685, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.9658026223672866, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.501274600802717, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7694401957537627, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2342329613868372, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3292458514924554, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.11003332250481901, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8859871983937143, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5736012164409268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0670408787887187, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.27294522989715475, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.850787177730272, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.020800709833361464, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4976837871524817, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.481906260831418, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.25437232965505174, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.357052250617037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9228917793485235, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.075750409418227, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.743364069958176, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.420235286835802, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.9658026223672866, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.212382254650433, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.81877097341652, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5014562450511728, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.39288231741085355, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2759428917039366, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.46894401108267825, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3447485660776402, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.142228517313802, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6467188525191057, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.8931015454902846, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7483692661962151, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3243043735312523, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0483311593344937, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.43498469265279693, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5840033906491268, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.09599190699975724, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3058003691005498, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8832814921975511, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.4322002674170458, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.9658026223672866, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.226159712116197, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9769497837810812, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5014562450511728, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9939815524119225, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8741887317146133, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3763380171928638, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2689361971721429, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7793437112414165, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.27294522989715475, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.8931015454902846, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.4053788627886927, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1455142721151877, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -4.160669920191504, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09161290020134477, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.357052250617037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.45632404935033377, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5652956936550633, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.743364069958176, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8681678258266685, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.9658026223672866, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.212382254650433, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.81877097341652, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.10342338977113186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8151211789104729, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2759428917039366, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.825637583887937, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2689361971721429, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5210170848597735, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4827004946903006, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.6016634372389733, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.623421051210928, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.03827742186047711, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0483311593344937, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2031510499065019, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.357052250617037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9228917793485235, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5652956936550633, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.723213116437646, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2650022490403576, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.9658026223672866, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.10245697244405627, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9748158296643524, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6302188897744385, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.13951802385083678, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6566597054501395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.49902426908388314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8056069003245169, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9251752751649283, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.129102676043816, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.9198646039706606, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.22510727877017733, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1455142721151877, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3413099256571954, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.46102065505725687, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9508255164998272, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.45632404935033377, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8230285955823073, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.644284352586484, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.5079555541581673, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.8553097592960324, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.066235586052951, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7289820986293132, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3015773532718569, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4839034314947588, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6566597054501395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5634349124935069, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3520934920438163, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1132300379637714, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8801004640531256, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7309801864116783, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3445070766750289, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7348322689167186, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5973489176580432, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09161290020134477, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9508255164998272, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1828527130921944, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2592765107330117, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7821797835990858, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.5079555541581673, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.569835459404235, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.738236751122636, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7289820986293132, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.238066607970683, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7742664857050159, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8380234330143668, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6676541146727634, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2689361971721429, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9251752751649283, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.27294522989715475, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.8931015454902846, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.22510727877017733, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3240337984162105, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.481906260831418, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.46102065505725687, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.357052250617037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.45632404935033377, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5652956936550633, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.743364069958176, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.202565536138381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.780971603998342, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.212382254650433, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6146281709901718, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6302188897744385, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4839034314947588, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6566597054501395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6746169668415263, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.400194743864461, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5799207663736845, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5931341537555621, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9339633324966607, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.4053788627886927, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.19253358768147927, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5973489176580432, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8530286809493135, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9508255164998272, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7884808198277322, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8230285955823073, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7821797835990858, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.5079555541581673, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8211577532350081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.152209715935255, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9890828175149156, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2275572851204566, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0428993588520932, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.061218039852436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4009175414886317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.616529273535332, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.253352689854667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6319726947983408, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2198569092238944, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07939646812581724, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.449258012658809, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09320408186793949, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.40507441426801405, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6381631033753223, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6177340096854465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.17285326791819677, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9619340589186732, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8584618867121783, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7590081891842668, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.45707424389213896, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5461475445831003, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2275572851204566, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0428993588520932, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.16226373944321626, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4009175414886317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8216428022933573, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.253352689854667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6319726947983408, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8902129763048368, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07939646812581724, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6332911882476948, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09320408186793949, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.40507441426801405, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6381631033753223, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3605578542232026, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.17285326791819677, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.699200061561288, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8584618867121783, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7590081891842668, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.45707424389213896, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5461475445831003, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2821132298706372, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5799624500097621, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.061218039852436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7345428126236773, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6642869190268192, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.451312924106588, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.538856338542905, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4669421946785186, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1109563312009301, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9407697993528189, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08018479636224007, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.08654562527792753, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6736608242598779, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6177340096854465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6433260400271703, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6122325765382133, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6714063799118212, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6641556013738943, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.12478871960834459, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08228822329380114, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4616867948043923, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8320944458836419, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7084379795805167, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.964659101255231, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.290022138706795, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.253352689854667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9459911722302223, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0628058473894355, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8387623331297804, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.449258012658809, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.20737077050456462, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5580656173672943, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.42425711788881876, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0857877603053256, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4317155859159465, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9619340589186732, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.11586095530705498, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2645403444277169, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17222141971052368, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1515248242294245, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2275572851204566, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0428993588520932, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3029235219893547, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.981373041330432, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.618102488619199, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.932598571853228, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6319726947983408, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2198569092238944, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9316821466702261, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.449258012658809, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.24552339845438378, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5580656173672943, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.11151278166549661, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4395011086038227, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4317155859159465, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9619340589186732, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7057312524966255, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20391416853983535, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.45707424389213896, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.168381516914435, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4616867948043923, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5993260132413762, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.061218039852436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5780091601267794, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.464643231181149, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.451312924106588, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.193193186137475, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.277267572938805, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1109563312009301, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9407697993528189, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.20737077050456462, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8538718576404632, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0520151289461148, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6177340096854465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.18121058597723438, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6122325765382133, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8228263725720074, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6641556013738943, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.12478871960834459, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.207744022298303, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2275572851204566, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4130662300851156, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.061218039852436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4009175414886317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.616529273535332, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9405303239779479, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6319726947983408, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2198569092238944, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07939646812581724, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4979009040318572, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26619233006907284, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.40507441426801405, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6381631033753223, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3966507429649993, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9918516311866767, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5038654767754385, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8584618867121783, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7590081891842668, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.45707424389213896, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5461475445831003, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2275572851204566, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0428993588520932, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.061218039852436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4009175414886317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8216428022933573, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9005735387567995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6319726947983408, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2198569092238944, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8593898820924462, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.449258012658809, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09320408186793949, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.578710198560564, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6381631033753223, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6177340096854465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.17285326791819677, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.699200061561288, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9438165326749774, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4728070963768886, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.45707424389213896, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.17583507873804693, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4616867948043923, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6670635657685475, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3385191228826731, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5702593413098709, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.618102488619199, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.265708134040209, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.288177686996776, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1114298423032714, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5835523648047178, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.449258012658809, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09320408186793949, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3821789740867592, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7269121991339518, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.36998956316312503, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.31474327379451017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.1473368285297605, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8069387236712103, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07644819789698798, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.004985385520203556, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1674597013877024, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2275572851204566, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0428993588520932, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.061218039852436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.329738436056, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.305191422825079, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.253352689854667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6319726947983408, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2198569092238944, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07939646812581724, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6294995238728522, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09320408186793949, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.40507441426801405, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6381631033753223, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7832164454609336, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.17285326791819677, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9619340589186732, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8584618867121783, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7590081891842668, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.45707424389213896, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.17874621968743232, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2275572851204566, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0428993588520932, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.061218039852436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4009175414886317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1343975439797678, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.253352689854667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9305074125143948, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3968293068624058, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.44257354171312135, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7470711416465956, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09320408186793949, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.40507441426801405, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6381631033753223, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6177340096854465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.17285326791819677, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.47017628752187146, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.005012902826611376, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4728070963768886, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.45707424389213896, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5461475445831003, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4616867948043923, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8229285492582068, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.39571046648258645, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.964659101255231, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.618102488619199, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3027128437203603, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.193193186137475, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.8073131902419055, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07939646812581724, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.449258012658809, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.20737077050456462, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5580656173672943, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6381631033753223, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.141940840298688, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4317155859159465, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9619340589186732, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.11586095530705498, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2645403444277169, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.02308394066989894, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3960516225093624, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2275572851204566, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0428993588520932, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4349941373210879, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6231228565776517, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.618102488619199, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.265708134040209, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6939885723536381, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2198569092238944, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07117028982971363, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6271540406512495, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.14508622575608005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.40507441426801405, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5840593889353244, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6177340096854465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.17285326791819677, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0929042371794733, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41480108556762163, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4728070963768886, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6311984998952898, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.168381516914435, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4211312008970953, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0428993588520932, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5105260080733571, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4009175414886317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.618102488619199, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.253352689854667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.193193186137475, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2198569092238944, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9110927307745615, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.449258012658809, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09320408186793949, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.40507441426801405, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.42425711788881876, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6177340096854465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4317155859159465, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.101373224322417, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.11586095530705498, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.048752626380568764, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3361802517216119, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09082214485299234, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4616867948043923, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4933400494071537, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5406161478913122, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.964659101255231, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.618102488619199, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.253352689854667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.124446382603822, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0628058473894355, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8387623331297804, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.449258012658809, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8832227125185672, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5580656173672943, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.42425711788881876, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.673451137833696, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4317155859159465, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9619340589186732, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09364420166380469, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2645403444277169, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.02308394066989894, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.168381516914435, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4506042036161073, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0428993588520932, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9024637696005864, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4009175414886317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.616529273535332, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.253352689854667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6319726947983408, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2198569092238944, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07939646812581724, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.449258012658809, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09320408186793949, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4015319261552452, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6381631033753223, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5088410022121739, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0180946735595042, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9619340589186732, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9030156745647321, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8115047720714276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.45707424389213896, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5461475445831003, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2275572851204566, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8349113607419609, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5406161478913122, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.964659101255231, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.174087690839452, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7847914026152161, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.193193186137475, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4669421946785186, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1109563312009301, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9407697993528189, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6595451590617672, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5580656173672943, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.42425711788881876, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6177340096854465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6433260400271703, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6122325765382133, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.11586095530705498, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6641556013738943, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2547639548424409, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.168381516914435, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4616867948043923, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2516089710197564, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.051283506823884384, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6231228565776517, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8216428022933573, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.265708134040209, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1993405805879801, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2198569092238944, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3324957927553247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.449258012658809, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09320408186793949, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.42557248382211366, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6381631033753223, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6177340096854465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.009851471576228704, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6453752128685819, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8069387236712103, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07644819789698798, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.45707424389213896, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2739489520048024, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4616867948043923, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8443231955131975, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9956673002963934, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.279075153521222, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.618102488619199, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.253352689854667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6319726947983408, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2198569092238944, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5835523648047178, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9059691407266245, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09320408186793949, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.08595829240822889, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6381631033753223, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.068690696798865, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.31474327379451017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4876450926508192, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.287081607270089, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7800205738364474, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6311984998952898, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9132573684248786, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2275572851204566, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5993260132413762, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5406161478913122, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0886631580103954, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8216428022933573, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.253352689854667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.193193186137475, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0628058473894355, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8387623331297804, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4904710144474893, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.010290201104832503, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2844207869358294, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8644525809030523, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9362358879897852, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.17285326791819677, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9619340589186732, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.11586095530705498, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2645403444277169, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.02308394066989894, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.168381516914435, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1363647809537707, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7083688963153842, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.061218039852436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7345428126236773, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.618102488619199, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.480487997286896, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.538856338542905, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1114298423032714, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1109563312009301, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9407697993528189, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.17015444445128064, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.08654562527792753, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6736608242598779, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.36998956316312503, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6433260400271703, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7236087781021883, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.584066260839288, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.16820885150103168, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.08133900388455959, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1103626461329067, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2275572851204566, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2516089710197564, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.061218039852436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.276622593642673, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.618102488619199, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.451312924106588, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.538856338542905, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4669421946785186, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5835523648047178, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.23872167045365478, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08018479636224007, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9181527705520917, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6736608242598779, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.36998956316312503, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6433260400271703, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4481363057034079, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6714063799118212, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07644819789698798, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3633019422009436, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.168381516914435, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.059870773895062, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5993260132413762, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4012143185733769, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4009175414886317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.078289843402684, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.253352689854667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5638595628029243, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2198569092238944, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2961237433225252, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.449258012658809, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.20737077050456462, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.40507441426801405, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7575541201523712, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6177340096854465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3823989635602504, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.0284147497333858, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8490994218956165, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2645403444277169, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.02308394066989894, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5461475445831003, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2275572851204566, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7083688963153842, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.061218039852436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6779678841514127, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5615181181587294, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.451312924106588, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.38548326003819405, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4669421946785186, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5835523648047178, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.265643029963595, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09320408186793949, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.40507441426801405, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6736608242598779, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6177340096854465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6433260400271703, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0929042371794733, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8069387236712103, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.22401995802578178, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6311984998952898, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1103626461329067, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2275572851204566, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0428993588520932, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.061218039852436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4009175414886317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8331204508608372, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.451312924106588, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.538856338542905, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2198569092238944, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07939646812581724, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.763530281945469, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.30658000096858895, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.08654562527792753, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8566767931190568, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6177340096854465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6847820296024939, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7784281552098664, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.047335625532303416, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6641556013738943, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.12478871960834459, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1103626461329067, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5631720663291278, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5993260132413762, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5406161478913122, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.964659101255231, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.618102488619199, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5443235855789217, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.193193186137475, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07259580069659344, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8387623331297804, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8231545422675709, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1060049407770622, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0137404810665624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08306116764489896, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6177340096854465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.15960032867332052, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2497509382686396, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0771789710772297, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2645403444277169, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.02308394066989894, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.168381516914435, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 2
    created: 0
    members: [10000, 10001, 10003, 10004, 10005, 10007, 10008, 10009, 10010, 10012, 10013, 10014, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10084]
    representative:
      id: 9915
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.0795218330643956, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.48730059897315814, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.14749680158499867, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.21180640892654046, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.5317968259385886, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.040271146912310485, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.538856338542905, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.474334272470535, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.1109563312009301, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.8438629131805524, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.09320408186793949, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.6037672585576555, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.6381631033753223, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.6177340096854465, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.17217741810399304, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.6189031266725478, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.7812334435220286, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.30875170307779, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.8495162265756009, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.009708585720181295, enabled: true}
  - id: 93
    best_fitness: 10
    last_improved: 93
    created: 75
    members: [10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056]
    representative:
      id: 9925
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.0032535287417064, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.08813853229611923, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.2607690939846963, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.458680552356054, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.5839822171362402, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.37763513205470245, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.4956468142130158, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.3530324975770758, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.093740815924213, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.4981444183119828, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.4150709573430416, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.2006279805508651, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.8100641883239126, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.43633948238329257, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.8781652474688073, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.557199917504667, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.0189616027972477, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.4047596474133626, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 2.115529435890091, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.474635912371292, enabled: true}
  - id: 94
    best_fitness: 10
    last_improved: 96
    created: 75
    members: [10057, 10061, 10067, 10070, 10071, 10073]
    representative:
      id: 9941
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.238066607970683, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.9414552351801091, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.3018535095916333, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.02823326555112954, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.111012552945716, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.7719415995029312, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.6841057268663409, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.7309801864116783, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.9209875807570652, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.36328151036266887, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.5973489176580432, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.15201279104086268, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.9508255164998272, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.7884808198277322, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.48726738868664365, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.7821797835990858, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.5079555541581673, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -3.548999850988006, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 2.953775927616312, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.7289820986293132, enabled: true}
  - id: 100
    best_fitness: 10
    last_improved: 98
    created: 97
    members: [10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098]
    representative:
      id: 9903
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.2275572851204566, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.7083688963153842, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.061218039852436, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.7345428126236773, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.2428565780903646, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.451312924106588, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.538856338542905, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.4669421946785186, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.1109563312009301, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.9407697993528189, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.08018479636224007, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.08654562527792753, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.6736608242598779, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.6177340096854465, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.6433260400271703, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.6122325765382133, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.6714063799118212, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.6641556013738943, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.12478871960834459, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.1103626461329067, enabled: true}
  - id: 101
    best_fitness: 5.035069413491678
    last_improved: 98
    created: 97
    members: [10058, 10059, 10060, 10062, 10064, 10065, 10066, 10068, 10069, 10072]
    representative:
      id: 9982
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.8813251011643508, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.9414552351801091, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.9880984101658752, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.8859871983937143, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.2689361971721429, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.0670408787887187, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.25977074032767744, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 3.8931015454902846, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.3314447356819874, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.6979621399614135, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.30676408467247307, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.43498469265279693, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.357052250617037, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.5867321690468577, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.5652956936550633, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.743364069958176, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.3967994330484395, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -3.9658026223672866, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.3164086765517051, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.81877097341652, enabled: true}
  - id: 103
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10002, 10006, 10011]
    representative:
      id: 10002
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.7859267033105598, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.3602755111900253, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.4550918080488008, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.027123236559311814, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 3.1029796294971503, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.7358843074956005, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.1811769948564754, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.7549812318570344, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 3.113487180081455, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.9398305750375754, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.3178110739260592, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.2582826734311802, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.6381631033753223, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.6177340096854465, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.17285326791819677, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.2819795336501303, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.3018774194183687, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.452639293997668, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.06634662616587828, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.5461475445831003, enabled: true}
  - id: 104
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10015]
    representative:
      id: 10015
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.2275572851204566, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.518811430047391, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.2024586245968446, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.5695072670187529, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.5022244671657812, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.253352689854667, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.9036424227742309, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.284049959964294, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.2493290386380491, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.1326488749878636, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.469294545996802, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.2582826734311802, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.6381631033753223, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.4885507938288962, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.6491964262807821, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.8665386581132887, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.8037063025921922, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -2.1017746855799206, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.3483879355692865, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.5461475445831003, enabled: true}
  - id: 105
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10063]
    representative:
      id: 10063
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.37455065210357924, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.39288231741085355, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.5565930498293779, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.46894401108267825, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.2689361971721429, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.992187569553956, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.4827004946903006, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.9129760561316207, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.3194996280017024, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.3243043735312523, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -2.0483311593344937, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.5624846621868802, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.5840033906491268, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.09599190699975724, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.5976611810495894, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.3616720044184851, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.9420554989625036, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -3.622827781986413, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 2.152209715935255, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.32849558476866253, enabled: true}
  - id: 106
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10099]
    representative:
      id: 10099
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.5631720663291278, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.5993260132413762, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.5406161478913122, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.964659101255231, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.618102488619199, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.5443235855789217, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.193193186137475, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.07259580069659344, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.8387623331297804, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.8231545422675709, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.1060049407770622, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.0137404810665624, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.08306116764489896, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.6177340096854465, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.15960032867332052, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.2497509382686396, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.0771789710772297, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.2645403444277169, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.02308394066989894, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.168381516914435, enabled: true}
champion:
  fitness: 10
  generation: 2
  genome:
    id: 293
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4232872995923205, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2640396883822755, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3827729501075978, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8976292359862408, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4974358313840606, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.654856654513353, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2780399869193222, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8860961623152259, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3130072455112727, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6826247281527378, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.012036014738309841, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.40507441426801405, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4403512716793248, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6177340096854465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7738426821524678, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9721743758441967, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8499622691167497, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9882995973432109, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6141978296607331, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6403315948298829, enabled: true}
history:
  - [0, 0.6639776195446514, 0.013083632214861342, 0.09159590274964773, 0, 63, 3, 6, 20, 0]
  - [1, 3.2477109443096475, 0.21553873879704086, 0.5963921992851955, 0, 153, 6, 6, 20, 0]
  - [2, 10, 0.5846979169308671, 1.3302367763007314, 0, 293, 3, 6, 20.01, 0.01]
  - [3, 10, 1.1470267017377032, 1.9736371780231454, 0, 300, 3, 6, 20, 0]
  - [4, 10, 1.6723922243898073, 2.568647364711275, 0, 400, 4, 6, 20, 0]
  - [5, 10, 2.167175693004961, 2.8280499455308603, 0, 500, 4, 6, 20, 0]
  - [6, 10, 2.7292714758970953, 3.118776822656676, 0, 600, 5, 6, 20, 0]
  - [7, 10, 3.037725140529692, 3.191564209952066, 0, 700, 3, 6, 20, 0]
  - [8, 10, 2.2817249373347366, 3.079474310625864, 0, 800, 6, 6, 20, 0]
  - [9, 10, 2.4137377582286392, 2.763649196340873, 0, 900, 7, 6, 20, 0]
  - [10, 10, 2.748267388013903, 3.1103912157864144, 0, 1000, 6, 6, 20, 0]
  - [11, 10, 3.4664725401049363, 3.383078081058972, 0, 1100, 8, 6, 20, 0]
  - [12, 10, 3.1266889614797773, 3.1550291533833428, 0, 1200, 11, 6, 20, 0]
  - [13, 10, 3.1098594708015237, 3.1756724462789583, 0, 1300, 12, 6, 20, 0]
  - [14, 10, 2.477918963833367, 3.0683559333282604, 0, 1400, 9, 6, 20, 0]
  - [15, 10, 3.0612344517808543, 3.3192816115092563, 0, 1515, 11, 6, 20, 0]
  - [16, 10, 3.462718289363943, 3.589341303522418, 0, 1602, 9, 6, 20, 0]
  - [17, 10, 3.3139677230603617, 3.249182378183306, 0, 1700, 10, 6, 20, 0]
  - [18, 10, 3.1328313118035824, 3.5774080860592923, 0, 1800, 11, 6, 20, 0]
  - [19, 10, 3.725834980489767, 3.5348103790151604, 0, 1900, 11, 6, 20, 0]
  - [20, 10, 3.0810735638607074, 3.572768562200359, 0, 2000, 11, 6, 20, 0]
  - [21, 10, 3.848750232137557, 3.5911886160287616, 0, 2100, 9, 6, 20, 0]
  - [22, 10, 3.660965935969594, 3.679101846207209, 0, 2200, 9, 6, 20, 0]
  - [23, 10, 3.3911336254003985, 3.6221631638414964, 0, 2300, 10, 6, 20, 0]
  - [24, 10, 3.9421381998503047, 3.824590349998746, 0, 2400, 10, 6, 20, 0]
  - [25, 10, 3.2611546216327456, 3.60171309320816, 0, 2500, 10, 6, 20, 0]
  - [26, 10, 3.4124630860792498, 3.5841565956258465, 0, 2600, 9, 6, 20, 0]
  - [27, 10, 3.0863023841776633, 3.4339547979357175, 0, 2700, 8, 6, 20.01, 0.01]
  - [28, 10, 3.256010083996592, 3.440413212783109, 0, 2800, 8, 6, 20, 0]
  - [29, 10, 3.146106072015201, 3.3890672066878698, 0, 2900, 9, 6, 20, 0]
  - [30, 10, 3.40571239280572, 3.4084617263538672, 0, 3000, 11, 6, 20, 0]
  - [31, 10, 2.8455214056691123, 3.2777967003820163, 0, 3100, 7, 6, 20, 0]
  - [32, 10, 3.277182784546896, 3.6975251161504583, 0, 3200, 6, 6, 20, 0]
  - [33, 10, 3.2325737542321646, 3.578793417395149, 0, 3300, 8, 6, 20, 0]
  - [34, 10, 3.117551159846132, 3.3417298801051176, 0, 3400, 9, 6, 20, 0]
  - [35, 10, 4.014201484995785, 3.8568112547367774, 0, 3500, 9, 6, 20, 0]
  - [36, 10, 2.7522169344914222, 3.2061610403197047, 0, 3600, 8, 6, 20, 0]
  - [37, 10, 3.2265470016589375, 3.3317098639494835, 0, 3700, 7, 6, 20, 0]
  - [38, 10, 3.4634396114586625, 3.5683477907409604, 0, 3800, 10, 6, 20, 0]
  - [39, 10, 3.113814542560163, 3.6125207353316133, 0, 3900, 8, 6, 20.01, 0.01]
  - [40, 10, 3.7357226849016576, 3.8310537762737815, 0, 4000, 9, 6, 20, 0]
  - [41, 10, 2.8878471779186565, 3.7524081504439732, 0, 4100, 11, 6, 20, 0]
  - [42, 10, 3.7842456115587266, 3.650860291299908, 0, 4200, 8, 6, 20, 0]
  - [43, 10, 3.5780320809547352, 3.7758928316537763, 0, 4300, 9, 6, 20, 0]
  - [44, 10, 2.852945582522575, 3.522226382175774, 0, 4400, 8, 6, 20, 0]
  - [45, 10, 2.978210361778082, 3.5293788589173576, 0, 4500, 8, 6, 20, 0]
  - [46, 10, 3.002043098373992, 3.645155097549237, 0, 4600, 8, 6, 20, 0]
  - [47, 10, 3.221513767895276, 3.7254187230121847, 0, 4700, 10, 6, 20.01, 0.01]
  - [48, 10, 2.743476604957151, 3.2438784725930794, 0, 4800, 9, 6, 20.04, 0.04]
  - [49, 10, 3.0466790640676193, 3.7350475021216143, 0, 4900, 7, 6, 20.04, 0.04]
  - [50, 10, 3.0146240145029264, 3.598132420789166, 0, 5000, 7, 6, 20, 0]
  - [51, 10, 2.5810277820868412, 3.2559803392717375, 0, 5100, 7, 6, 20, 0]
  - [52, 10, 2.98255268694612, 3.4075848618215363, 0, 5200, 7, 6, 20.01, 0.01]
  - [53, 10, 2.661884578517969, 3.351031890910516, 0, 5300, 6, 6, 20, 0]
  - [54, 10, 2.6551457040919706, 3.4065121245843333, 0, 5400, 5, 6, 20, 0]
  - [55, 10, 3.025046824471201, 3.430766495051481, 0, 5500, 7, 6, 20, 0]
  - [56, 10, 3.2407584764202513, 3.359412024827464, 0, 5600, 7, 6, 20, 0]
  - [57, 10, 2.839779427080356, 3.181738239791559, 0, 5708, 6, 6, 20.01, 0.01]
  - [58, 10, 2.844869243040817, 3.367596075281167, 0, 5800, 7, 6, 20.03, 0.03]
  - [59, 10, 2.6176845370733157, 3.213949243098911, 0, 5900, 10, 6, 20, 0]
  - [60, 10, 3.160887049924197, 3.646471116019668, 0, 6000, 10, 6, 20.01, 0.01]
  - [61, 10, 3.262224093343499, 3.5917172227846144, 0, 6100, 7, 6, 20.01, 0.01]
  - [62, 10, 3.1887657226849977, 3.447917604634576, 0, 6200, 6, 6, 20, 0]
  - [63, 10, 2.6857688182673365, 3.1240707279722706, 0, 6300, 8, 6, 20, 0]
  - [64, 10, 2.8393251043498187, 2.974186622810543, 0, 6400, 8, 6, 20, 0]
  - [65, 10, 2.6968036335647194, 3.014511465847003, 0, 6500, 7, 6, 20, 0]
  - [66, 10, 3.138206105725237, 3.656582619526561, 0, 6606, 8, 6, 20, 0]
  - [67, 10, 2.798246310994446, 3.222046040451694, 0, 6700, 10, 6, 20, 0]
  - [68, 10, 2.3196985175042446, 2.9069651902858227, 0, 6800, 10, 6, 20, 0]
  - [69, 10, 3.125128175470944, 3.4157911804609076, 0, 6900, 9, 6, 20, 0]
  - [70, 10, 2.67166082745018, 3.440334740752317, 0, 7000, 9, 6, 20, 0]
  - [71, 10, 3.145290438331441, 3.425837245060599, 0, 7100, 10, 6, 20, 0]
  - [72, 10, 2.891077667505682, 3.2523472587475237, 0, 7200, 10, 6, 20, 0]
  - [73, 10, 3.740192231389985, 3.63971975269625, 0, 7300, 10, 6, 20, 0]
  - [74, 10, 3.1426263558846266, 3.553589576029673, 0, 7400, 11, 6, 20, 0]
  - [75, 10, 3.2292364386583534, 3.526653712590264, 0, 7500, 11, 6, 20, 0]
  - [76, 10, 3.082171464119253, 3.551420563823769, 0, 7600, 10, 6, 20, 0]
  - [77, 10, 3.515795599045134, 3.541511432143623, 0, 7700, 10, 6, 20, 0]
  - [78, 10, 3.279439014755935, 3.6869390927925068, 0, 7800, 10, 6, 20, 0]
  - [79, 10, 3.5167985418151226, 3.5682784553563156, 0, 7900, 11, 6, 20, 0]
  - [80, 10, 3.1890812288901627, 3.6612989263880884, 0, 8000, 10, 6, 20, 0]
  - [81, 10, 3.2394404102771723, 3.4799230977988977, 0, 8100, 11, 6, 20, 0]
  - [82, 10, 3.693319567514422, 3.793742192012539, 0, 8200, 10, 6, 20, 0]
  - [83, 10, 2.535274309399008, 3.166847746170536, 0, 8300, 10, 6, 20, 0]
  - [84, 10, 2.7289744564942793, 3.249867420894614, 0, 8400, 10, 6, 20, 0]
  - [85, 10, 3.2948410206563996, 3.710088003105464, 0, 8500, 9, 6, 20, 0]
  - [86, 10, 3.1292997981775077, 3.7446765259262516, 0, 8600, 9, 6, 20, 0]
  - [87, 10, 3.209750362696702, 3.7156249778005725, 0, 8700, 7, 6, 20, 0]
  - [88, 10, 2.688389156052119, 3.184141461209204, 0, 8800, 7, 6, 20, 0]
  - [89, 10, 2.6555301080592995, 3.310444528471618, 0, 8900, 5, 6, 20, 0]
  - [90, 10, 3.2412389305013223, 3.4281476414659724, 0, 9000, 5, 6, 20.01, 0.01]
  - [91, 10, 3.0862207721341184, 3.3109548611317945, 0, 9100, 5, 6, 20, 0]
  - [92, 10, 3.385657514565936, 3.753390984099493, 0, 9200, 5, 6, 20, 0]
  - [93, 10, 2.977488924798793, 3.6106426036093655, 0, 9300, 5, 6, 20, 0]
  - [94, 10, 2.1900036983905484, 3.0138100075673773, 0, 9400, 5, 6, 20, 0]
  - [95, 10, 2.7255915874887195, 3.3521311468973938, 0, 9500, 4, 6, 20, 0]
  - [96, 10, 2.624855647997639, 3.506833068836747, 0, 9600, 4, 6, 20, 0]
  - [97, 10, 2.9229057636199087, 3.478844166194154, 0, 9700, 6, 6, 20, 0]
  - [98, 10, 2.5918556214817654, 3.2414310654860743, 0, 9800, 6, 6, 20, 0]
  - [99, 10, 2.7651288316763707, 3.3044720206047336, 0, 9900, 5, 6, 20, 0]
# checksum fnv1a64 d2204d7d8176caf7
