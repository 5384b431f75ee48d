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

rng: 12209885036451649265 3357963195491640392 7504173830492160801 9528556280042852384 192048136018324969 1234218696352114738 17988836653012967646 11601659986643536885 58149196111951984 11372652347644890092 4436411343766130028 7417311367327104427 10912229269602820527 13818422245935927299 131922809744903234 9737625168638222189 15979602472887651892 14371785783500304890 554544950924949723 5546900682734890290 6625865615084789693 18354214825101541362 12489652889202192823 5388245460060930984 17505421946050701229 13836267717053515705 5907330197265979780 6663136599419204692 12059574921415284533 1007956568447037415 4531392179130009369 15502801092214980878 15388259215352918385 14230635190961553924 9349116145656724732 1826447586490628151 3295218783439851696 2023587305474234511 774956990276116740 17421369510627446310 11756617067651890950 6262975870781804482 3767624949460992481 2720924197825732735 15079644904682776789 6175680060076879014 15604350200763854532 10427658445285796981 1510849664311480423 6742640676492551241 11925191806537543021 1389202021900657485 5851737330593701510 16378029780199800558 13087605540961541714 16074550375754211878 16730796046178730332 16608693581521432990 17670507655690161304 8069910477762054639 17323597655946419825 6937370517248714237 14429494557662534967 13539483321268779526 8864109329018327 14309546437581020842 12371639387900683067 11991267784597209390 7683651416601157271 16400800653072359291 9472705929961158214 3266964336022263524 6191794910159239620 2614943710355994638 1694166076472212583 17514917324384855413 3659561259753671625 16199577230346271682 18311954676470090813 1841836965961818696 8399462203437935218 4033400362353734082 12664017103738015098 16476245162562722327 5532301445685503162 4193274212448213156 15221695495683428489 9561840793664780271 7545304717328755896 13799884364676068587 11992898733443884184 11208151088365808510 2745289607048481688 17207218590548218640 7346296671718812178 8047646053737948822 7911224294365694885 7772293383199553526 2992664467348302857 13905107706872154291 14672703477498090631 514169734043991009 14231890592594554082 988594037681691018 13681280198950265720 14821698365142109116 14341059869181911406 18271944488101773269 1920462792128719211 17361270828255146223 10895114229989352415 14149548388715735994 10479623611662860880 12702652023893373690 11057960120357637087 12742567560600110625 16449114463469681896 6528160743655249961 12678865797973363411 15138398396134287788 14952717879088483150 11404162018000441152 9707381599755842462 338573969058896541 17787350877765601238 13005301350965605302 430221495306790609 14376876661031345630 12284382140554356362 15131494303154280907 2248082563205101315 6398883668321352060 17176246053841126707 8763783809210120439 10530777889470357428 17732130036782170470 2398738804184630049 17785944961063629240 9100658817155049609 8643535796167058713 15866015556049389170 503355697083741314 17909552445093141956 7961768195400436509 8113924137546550394 4960311467216904207 4720818226932332968 7157499370460962670 15434457937155866750 4995111672716227730 16304993124655251034 16422606918035291458 1947289515946135338 8813909172008948308 12390380808481456956 3747919324750656702 13266428137183635725 5896977053741584591 15829747080256423681 3981383385302231276 7064942393637719798 6816263411331451970 3689579138811979546 8138287456174183871 10408743794338124218 5944431184031807906 9422469196438820547 737916980195687533 3001006504434292148 6648039369445908595 9325091632410428145 13160776234237659462 1109972972929088821 6218184243238654616 6108363561032702772 15263090872019582072 7069831595292795128 14665523145554216954 5877245645130699101 1565353444658934806 13370217725857200114 730985578806483960 16790396992692693669 4319571005876216709 11168004151380589517 878895025985323371 15046146901639639585 16745926829670259083 5888810051584772403 11960803466734791329 11942797757554192043 5726664380498492574 17865169549659703215 12622003380858011265 5408077519306518359 15891013794366143993 13415417233369726593 15693127576592627790 7235130805684634811 15985131780834946425 7035321113548564662 12178351709955020339 6104691115590812537 2856191758142287300 18054135142529878791 7828801586539246499 16626048590122496759 6757127122085733175 15315018982901586866 10933335778782852111 1790922382869169920 7961688456872842317 11048774276442148374 6821242744647121017 5067905620795190803 10598086161768672927 12601323569540512453 18181934469327679468 16151219673533065628 12540782728139847261 14615907710899332559 586893814726350308 6906843970601667002 23046877920143603 2931063808921003580 10310807518560517014 13956894960662526521 6483839495335790336 17294716419621136541 11726858115261291205 11284979942346896679 4468522491344785216 976292403808068826 13244689595016329512 17255127120395148817 457103351699258553 8626176316758795382 7009868620538942561 15039716078572435946 13649485018600039218 13267593341153229538 1244645275730562512 3646483272455865530 14230844307647744119 6864085096787175736 16351062042843229880 520847438004135640 16148129628994024202 133811924862502493 13830768661965057000 9658831158306907497 18233665764055460158 14304788328114152927 14417473080510360272 11828801275301748955 5624388176678882125 13463384487334051426 2582722553382982571 15877258591716934870 12020070875385377812 15454393578460440639 2045174537656003135 1251126826843773746 13986914280775038557 4859527286097215397 2319674583259861804 3266392340168551987 13781344860686577529 11503978539483076166 6792676383785974032 17367112824809775533 9358754838278810152 12258164339732724031 520035858585430916 14405820218668420076 11030109051967547877 18191104122610273967 1106172207419178525 15233234585569699369 6058313819782271566 484525998711094262 12703553587581301061 577650635404643662 16687238722672418010 3689457012314299493 18110996264366938709 7519046152405514361 3489502880613026688 11220957456485551740 11197066060804140290 9963654801583105156 14432401121694970070 2293581808204446998 14089896686198853435 15434399867445605970 9929742582965096138 7270999517255562362 15242660897197814918 3077825158519443830 8418354753441830370 4840295732224591124 3753420545976854199 9453249751083984543 16064707370253869384 16515795484035920562 8116520347578676146 8120190560624189629 6486145228629755679 9117576424258478897 16962181649308268914 16117483808561140319 16455599175182370351 312
next_genome_id: 10100
next_species_id: 31
threshold: 6
innovations:
  next_node: 12
  next_innovation: 20
  connections: [[0, 5, 0], [0, 6, 5], [0, 10, 16], [1, 5, 1], [1, 6, 6], [1, 8, 12], [2, 5, 2], [2, 6, 7], [2, 9, 14], [2, 11, 18], [3, 5, 3], [3, 6, 8], [3, 7, 10], [4, 5, 4], [4, 6, 9], [7, 6, 11], [8, 6, 13], [9, 6, 15], [10, 5, 17], [11, 5, 19]]
  splits: [[0, 5, 10], [1, 6, 8], [2, 5, 11], [2, 6, 9], [3, 6, 7]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7443137946054892, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.636747563879748, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.322155191119252, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1642909132342243, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.676047162244134, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.32567718950199537, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.714070382654935, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.249228096725172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.515678437548185, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8070949072576303, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9710566552521525, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.522135428169271, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8752921194347576, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3313518134000557, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0302343999532135, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1064409970443174, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.43921110232181226, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.438183658778986, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.529455249513798, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5230107412309453, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7443137946054892, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3477710706749346, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8356016778792237, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.685798167378407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8689655865579691, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.18254708119222124, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5807792800694637, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.4164739172035015, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4040938228538463, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6824488095723937, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0220211729304456, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.9609268886746714, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.37789756162726, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24845710566880141, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19942579896445967, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0679993805341848, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0615592906684161, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02315621670676493, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.567615912500449, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8070949072576303, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7443137946054892, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.287697303634018, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.322155191119252, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3313518134000557, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.676047162244134, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4126319297903037, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.714070382654935, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.249228096725172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21211321959251994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6824488095723937, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7443137946054892, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.9609268886746714, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2632638705396795, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3955645999506674, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8689655865579691, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7240905769452324, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0615592906684161, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.28532058382421277, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7017484376625217, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.055289004092679145, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9792776874949428, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.522135428169271, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3221770399519435, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3313518134000557, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47158506510299164, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2660333705518994, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11035871149687101, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.438183658778986, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.207570676494934, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5230107412309453, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0435343450297514, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.8085667999236135, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3162984443511565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5155471776402241, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7750761373527559, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5000357370611066, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2136251288401356, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.596703603142792, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3402645646975939, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7388976311886926, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.626606390023621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.073110577837061, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4575059240795212, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.691006755833392, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7784432943009075, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3237677057840584, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5901542723727586, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.006946563339169, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.850857692984877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.9118440022989933, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9792776874949428, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.522135428169271, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8752921194347576, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3313518134000557, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.614199036799967, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2660333705518994, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.06790299577981357, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.438183658778986, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6844491191783861, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5230107412309453, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7443137946054892, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7031182394714177, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.297177333144232, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1642909132342243, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.676047162244134, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.32567718950199537, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.3876253716102913, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.249228096725172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.515678437548185, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8070949072576303, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8168492512554442, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.7162250344649777, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2690074374801573, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24845710566880141, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5039470866026989, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3237677057840584, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.371161927256846, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.11447568584403503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.2197057495086994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8070949072576303, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0435343450297514, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.9828830521200813, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3162984443511565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2291636691721033, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8907999507450536, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3936677945768304, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.35734432624782597, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.596703603142792, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3947837528908975, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5545952508893766, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7443137946054892, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.9609268886746714, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2632638705396795, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24845710566880141, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.676047162244134, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3237677057840584, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0615592906684161, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8986503745025658, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7017484376625217, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2877370513828119, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0435343450297514, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.0089863460266333, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3162984443511565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8281908894521248, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7750761373527559, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5000357370611066, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2136251288401356, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.596703603142792, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6080773774171773, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.6276637498071485, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7443137946054892, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.933448136202447, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.322155191119252, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.26320159168069474, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.676047162244134, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5293066337706342, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2698156627984155, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3724910273226252, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.850857692984877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6824488095723937, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9764001360062728, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.7162250344649777, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.37789756162726, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24845710566880141, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3805363284954977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4855631331673753, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9514123919693733, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.596703603142792, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.020435104006818, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7219026677537725, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0435343450297514, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.8085667999236135, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3162984443511565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7519619143971136, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7750761373527559, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5000357370611066, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2136251288401356, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.853492297244635, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.190077890480926, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7388976311886926, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9792776874949428, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.522135428169271, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.984699140318726, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3313518134000557, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.05478493542121837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6622145742598173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.4375007427598425, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.626552058896928, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4827779504153141, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7219026677537725, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5457023762645068, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.522135428169271, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8752921194347576, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3313518134000557, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.46709087164397817, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7072366550624662, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.20591718702387407, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.438183658778986, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6844491191783861, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8386750478584417, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7443137946054892, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.7162250344649777, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.37789756162726, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3313518134000557, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.676047162244134, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11773537393815214, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5110929821004484, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.67915476548337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21211321959251994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6824488095723937, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.626606390023621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.8085667999236135, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7015656505254022, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5278439832652723, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0215585447853202, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14313409885348094, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3809962649100104, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.720673598548353, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20986044745656007, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9109816918380895, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7443137946054892, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.636747563879748, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.322155191119252, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1642909132342243, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.676047162244134, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.32567718950199537, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.714070382654935, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.249228096725172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15393181116252785, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8070949072576303, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.138527124764673, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.636747563879748, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.322155191119252, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1642909132342243, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.676047162244134, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.32567718950199537, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.7401103291089437, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.249228096725172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.515678437548185, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8070949072576303, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7443137946054892, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.9609268886746714, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.322155191119252, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8492637406714254, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6894331444461177, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3936677945768304, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.2821207300052624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.22147695535128, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6080773774171773, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2460346607218045, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7443137946054892, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.936896444717921, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.37789756162726, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11657466435523234, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.676047162244134, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3936677945768304, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8156325900609107, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3724910273226252, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7017484376625217, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.055289004092679145, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7443137946054892, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.222032789181136, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8752921194347576, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7282867922228164, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5257233721113371, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1560100069213304, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.20591718702387407, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.438183658778986, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6844491191783861, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7219026677537725, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4959510752128129, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.636747563879748, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.478852540838386, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1642909132342243, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8822691087247818, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3936677945768304, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.35734432624782597, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.249228096725172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.515678437548185, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5929684760619105, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7443137946054892, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.7162250344649777, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.08773955348519952, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3313518134000557, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9088301105743692, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5479827851412136, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.47828420088127, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.337557956352563, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.563214289306858, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8070949072576303, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.45826622359980895, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.4860389255447077, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.525894019480582, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5753355295182302, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.16611600071188926, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0016291592291862, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.371161927256846, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6128262116064823, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6080773774171773, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5542273314585973, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0435343450297514, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.8085667999236135, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2632638705396795, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5155471776402241, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5195448741044019, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9030642409580181, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2136251288401356, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.911004618977679, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21211321959251994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9109816918380895, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7443137946054892, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.222032789181136, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.074745038278767, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1642909132342243, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.05478493542121837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4855631331673753, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.824070141258617, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.238097533269736, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4827779504153141, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8266804077879497, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9792776874949428, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.636747563879748, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.7706379412850697, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.35729212874424443, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8907999507450536, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3936677945768304, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8193304226850362, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.631414426769163, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6844491191783861, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5230107412309453, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7443137946054892, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.325590120558267, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.47953001916869953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3313518134000557, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9088301105743692, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5479827851412136, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5807792800694637, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.4164739172035015, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2366566337188035, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6824488095723937, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7443137946054892, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.4396321145822415, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8356016778792237, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3313518134000557, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9088301105743692, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7454716387475483, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.20923432448336854, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.67915476548337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4040938228538463, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6824488095723937, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9792776874949428, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.522135428169271, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8752921194347576, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3313518134000557, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8689655865579691, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14313409885348094, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3319907259566576, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.942306441932056, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1060974350004278, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9109816918380895, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7443137946054892, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7169443158921847, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.322155191119252, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3313518134000557, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8907999507450536, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6473802699368736, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.35734432624782597, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.67915476548337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21211321959251994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7903941836411965, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7443137946054892, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.636747563879748, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.322155191119252, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3397391514630248, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9088301105743692, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5479827851412136, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.35734432624782597, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.319616764733995, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4040938228538463, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5425128770001972, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2927235336646646, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.303214148408921, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2632638705396795, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3110706739931368, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8689655865579691, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3936677945768304, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0615592906684161, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.794542177376237, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7017484376625217, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.014619079323576104, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9792776874949428, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.522135428169271, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6030059338263412, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3313518134000557, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47158506510299164, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.010148943542365, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4979371813067275, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.66225782781228, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6844491191783861, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5230107412309453, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.947489692920674, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.636747563879748, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.6692474034616485, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8492637406714254, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.16611600071188926, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.068849301592419, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4882311927333927, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4440183008027727, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6080773774171773, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9713166533630182, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7443137946054892, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.636747563879748, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.2762287145385254, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3313518134000557, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8907999507450536, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05853082425313283, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.35734432624782597, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.67915476548337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21211321959251994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6824488095723937, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.626606390023621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5312891003300058, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3162984443511565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1642909132342243, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.676047162244134, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.257384568148331, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.714070382654935, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.249228096725172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.515678437548185, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8315397498082602, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.31165421958277606, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.8085667999236135, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3162984443511565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0502607304282956, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7750761373527559, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5000357370611066, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.714070382654935, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.249228096725172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.6849158689506547, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7388976311886926, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7443137946054892, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.222032789181136, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.180805411161932, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24845710566880141, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6103287217137932, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3237677057840584, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.371161927256846, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.596703603142792, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.850857692984877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8070949072576303, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.25647682856423404, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.9609268886746714, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.322155191119252, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1601263109312367, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8907999507450536, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3936677945768304, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2616755233295702, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.22147695535128, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.27057889158184123, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6824488095723937, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.007181801952143, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.05663183175796149, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.074745038278767, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1642909132342243, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.05478493542121837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4855631331673753, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.824070141258617, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.060532920077022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4827779504153141, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.293459509745759, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.626606390023621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.8085667999236135, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.37789756162726, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9486046659345638, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.0636326310324905, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14313409885348094, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.371161927256846, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.988071409961718, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21211321959251994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8070949072576303, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1238822258052095, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.636747563879748, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5889593117353364, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8492637406714254, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.676047162244134, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.068849301592419, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.361303327221747, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02315621670676493, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6080773774171773, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9713166533630182, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7995077167595385, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09369851718834024, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3162984443511565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.172280985325322, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31522518027677765, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6619158899793987, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2136251288401356, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.252281966381168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2954511195585292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7388976311886926, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7995077167595385, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09369851718834024, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3162984443511565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4134792665085324, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31522518027677765, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6619158899793987, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2136251288401356, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.163418744106792, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2954511195585292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7388976311886926, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7995077167595385, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09369851718834024, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3162984443511565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8293182069387401, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4527923484061326, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9566279124200308, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6973523665646624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.252281966381168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.164021061607174, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.768878429621741, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7995077167595385, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09369851718834024, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3162984443511565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8293182069387401, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31522518027677765, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1004244517168056, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2136251288401356, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.252281966381168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7892575255201658, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.968528320399178, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7995077167595385, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17976452704580176, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3162984443511565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8293182069387401, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7873900103184105, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6619158899793987, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2136251288401356, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.252281966381168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1574075388188727, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.9232911064220373, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7995077167595385, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09369851718834024, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3162984443511565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8293182069387401, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31522518027677765, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5003143573909803, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2136251288401356, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.011016548634914, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6552760438343304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7388976311886926, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4916575471201816, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09369851718834024, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3162984443511565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8293182069387401, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31522518027677765, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6619158899793987, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.827305336002839, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.252281966381168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1706187686782252, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.6600541110587694, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7995077167595385, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09369851718834024, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6524816897828241, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9087245077419781, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.38638755816037157, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3656894238051516, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2136251288401356, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.252281966381168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2954511195585292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7388976311886926, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7995077167595385, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09369851718834024, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.545892581290448, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.349418712365626, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5330826707733743, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6619158899793987, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2136251288401356, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.252281966381168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.408905597896368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7388976311886926, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8823756095691719, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09369851718834024, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3162984443511565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8293182069387401, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31522518027677765, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6619158899793987, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0607087082671387, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8351411810781819, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2954511195585292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7388976311886926, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.37678231977752097, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09369851718834024, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.4068057988826776, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8293182069387401, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31522518027677765, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6619158899793987, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2329681644105226, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.252281966381168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2954511195585292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7388976311886926, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.25855742791478487, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09369851718834024, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3162984443511565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0628244342634146, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.011449264813292892, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8589925407259198, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2136251288401356, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.184473720039828, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2954511195585292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7388976311886926, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9287722890519148, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09369851718834024, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3162984443511565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8293182069387401, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31522518027677765, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6619158899793987, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2136251288401356, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.252281966381168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2954511195585292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7388976311886926, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13815373472714865, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09369851718834024, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3162984443511565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8293182069387401, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31522518027677765, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8188677923909518, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2958777069093699, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.410302145906631, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2954511195585292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.886648201321284, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7995077167595385, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09369851718834024, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.457332110718059, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8293182069387401, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31522518027677765, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6619158899793987, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2136251288401356, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.89807748495237, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.02319502550566699, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.6210670676989465, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5474855416383771, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09369851718834024, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3162984443511565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6800140091962403, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7238559117317447, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6619158899793987, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2136251288401356, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.252281966381168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2954511195585292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7388976311886926, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.626606390023621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.8085667999236135, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8523869962312935, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.276135218423067, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.11092849877678151, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2736118847565501, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.603344827596767, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.892709503728583, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.515678437548185, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9424536374519772, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.626606390023621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.8085667999236135, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8523869962312935, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.276135218423067, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3245878546282433, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2736118847565501, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.603344827596767, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.249228096725172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.515678437548185, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7219026677537725, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.02573394450799682, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.03502214332251197, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8523869962312935, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.276135218423067, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.214662032737311, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.26802739978745266, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.603344827596767, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.769978989324982, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.515678437548185, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7219026677537725, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.626606390023621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.8085667999236135, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8523869962312935, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.276135218423067, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3245878546282433, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2736118847565501, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.603344827596767, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.840280335098602, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.515678437548185, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7219026677537725, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.626606390023621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.3934761859311053, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8523869962312935, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3294326231394468, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4268060229650957, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2089313869554305, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.603344827596767, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.249228096725172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.0994085778932225, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9990644118079473, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.626606390023621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.8085667999236135, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8523869962312935, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.276135218423067, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3245878546282433, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1765287157468644, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.603344827596767, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.249228096725172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.515678437548185, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7219026677537725, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.626606390023621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.587659127988358, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0593807796137271, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4162313137210072, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3245878546282433, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2736118847565501, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.603344827596767, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.249228096725172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.515678437548185, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8453344366147653, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.626606390023621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.8085667999236135, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8523869962312935, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.276135218423067, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3245878546282433, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2736118847565501, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.28472523103255565, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.868165919883514, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.515678437548185, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7219026677537725, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2375881524537458, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.4874276571081677, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8523869962312935, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.276135218423067, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3245878546282433, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2736118847565501, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.213337684586726, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.600695441603771, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.515678437548185, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7219026677537725, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8084852608641563, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.362624024387941, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8523869962312935, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.276135218423067, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3245878546282433, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2736118847565501, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.603344827596767, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.249228096725172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.515678437548185, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7219026677537725, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8337330671055502, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.8085667999236135, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8523869962312935, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.276135218423067, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5225327220441243, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.09461113714473557, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.2752559608227547, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.249228096725172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.515678437548185, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7219026677537725, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.28793667721572536, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.8085667999236135, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8523869962312935, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.276135218423067, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3245878546282433, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2736118847565501, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.603344827596767, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.34790252535204, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.515678437548185, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4739312092744068, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.626606390023621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.8085667999236135, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3030450882575706, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.276135218423067, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3245878546282433, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2736118847565501, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9493213153983486, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.249228096725172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.515678437548185, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7219026677537725, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.626606390023621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.8085667999236135, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2825423279783935, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.372279802549846, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3245878546282433, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2736118847565501, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.603344827596767, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.249228096725172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.7044967901730703, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7219026677537725, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7995077167595385, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7481685737292234, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3162984443511565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8293182069387401, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.06611106246115644, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.781213924304659, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2527907937122462, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.249228096725172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.846005036863749, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7388976311886926, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6411674467668651, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08345860263400762, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7194116019314554, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.801149049880122, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31522518027677765, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2866879473960937, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2136251288401356, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.249228096725172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2954511195585292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.025231400218807, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7995077167595385, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5149818791201992, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3162984443511565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4912948936815282, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.06611106246115644, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.781213924304659, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5331264485366412, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.249228096725172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5701873467487855, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.8702945496301595, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7995077167595385, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06975812091548256, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3162984443511565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5545768922758072, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31522518027677765, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.781213924304659, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2136251288401356, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.408314712558788, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1277572396924693, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.9508745953530426, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5889546139158173, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7481685737292234, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3162984443511565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5365769073211026, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.06611106246115644, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.781213924304659, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5350663406840019, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.249228096725172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.846005036863749, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7388976311886926, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.17488190465664566, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08345860263400762, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3162984443511565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6284055907761597, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31522518027677765, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.781213924304659, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2136251288401356, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.249228096725172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2954511195585292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.8457097295077904, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3287490850111403, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08345860263400762, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3162984443511565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5812124835952557, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31522518027677765, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.781213924304659, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2136251288401356, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.500755944116855, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2954511195585292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.9508745953530426, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2883510461112282, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08345860263400762, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3162984443511565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.34717775402815176, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.14486029952692256, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7345881207403555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2136251288401356, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.156387712609061, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2954511195585292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.8457097295077904, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8227783844572503, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.530912454026433, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.135289807524435, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06651331913726555, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.860585655905125, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.781213924304659, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2136251288401356, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.408314712558788, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2954511195585292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.414531015510083, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.40121336211924014, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08345860263400762, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3162984443511565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.34717775402815176, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31522518027677765, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6365119872333653, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2136251288401356, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.249228096725172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2954511195585292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.25863529208023417, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7122354898743608, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08345860263400762, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7151717307315337, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5812124835952557, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.06402731143774182, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.781213924304659, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6539922119787533, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.408314712558788, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2954511195585292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.546363781874446, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7995077167595385, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08345860263400762, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.6019291810046403, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.34717775402815176, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3250678723785105, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.781213924304659, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6867695365494844, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.249228096725172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3376607716538123, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.8457097295077904, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7995077167595385, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.699159288821622, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3329283735330644, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8293182069387401, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.06611106246115644, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3309361686501655, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2527907937122462, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.840619556763689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.846005036863749, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2063160765336938, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.22092861782728734, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08345860263400762, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3162984443511565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8293182069387401, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.06611106246115644, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.781213924304659, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2136251288401356, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.249228096725172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2954511195585292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.5957590346997668, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7995077167595385, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.546367956863953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.6019291810046403, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.801149049880122, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31522518027677765, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.781213924304659, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2136251288401356, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.249228096725172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2954511195585292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7388976311886926, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6843499564586047, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08345860263400762, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.6312274527371673, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5812124835952557, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31522518027677765, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.781213924304659, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2136251288401356, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.408314712558788, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2954511195585292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.9508745953530426, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7995077167595385, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08345860263400762, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.4758143152303744, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9380142834970349, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7030737453225977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.781213924304659, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6676444374722817, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.408314712558788, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2954511195585292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.9508745953530426, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7995077167595385, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08345860263400762, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3162984443511565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6135689916803393, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31522518027677765, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.781213924304659, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2136251288401356, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.249228096725172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2954511195585292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.9508745953530426, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7995077167595385, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08345860263400762, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3162984443511565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5812124835952557, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31522518027677765, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.781213924304659, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2136251288401356, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.44223859570296, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2954511195585292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.8457097295077904, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5214339541349655, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.996177015276531, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3162984443511565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8293182069387401, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.0793573651338101, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.781213924304659, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2527907937122462, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.563280694758054, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.846005036863749, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7388976311886926, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7995077167595385, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08345860263400762, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.6019291810046403, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6900965083411232, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31522518027677765, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5133134507438533, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2136251288401356, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.249228096725172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2954511195585292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.178848234126581, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 3
    created: 0
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10030, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10041, 10042, 10043, 10044, 10045, 10062, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078]
    representative:
      id: 9967
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.7443137946054892, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -3.5842278232249836, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.7615446414847118, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.3313518134000557, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.43769477206662233, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.2660333705518994, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.20591718702387407, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -4.851988076134775, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.7831132061255204, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.1665940176793308, enabled: true}
  - id: 19
    best_fitness: 10
    last_improved: 82
    created: 80
    members: [10040, 10047, 10048]
    representative:
      id: 9935
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.7443137946054892, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.284620507756795, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.37789756162726, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.11657466435523234, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.744461463080716, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.2012542302965632, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.603344827596767, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.4428284864652344, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.850857692984877, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.8070949072576303, enabled: true}
  - id: 27
    best_fitness: 10
    last_improved: 97
    created: 97
    members: [10031, 10046, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10063, 10064, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9993
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.7995077167595385, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.007184758177329928, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 3.3162984443511565, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.0057159719677038, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.4858809036116233, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.781213924304659, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.2136251288401356, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -6.249228096725172, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.2954511195585292, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.2163974098033421, enabled: true}
  - id: 28
    best_fitness: 3.8177954098050266
    last_improved: 98
    created: 97
    members: [10029]
    representative:
      id: 9943
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.7443137946054892, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -3.7658524945778447, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.809979148347479, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.1662733235271172, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.676047162244134, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.3237677057840584, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.4979371813067275, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.028041746721760408, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.850857692984877, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.9226084756309211, enabled: true}
champion:
  fitness: 10
  generation: 3
  genome:
    id: 336
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2043144443074718, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7041704463238132, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.325379509463586, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.366178526508979, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6324293501899192, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4341069137393745, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7061007825513218, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5517229614835326, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9338195931492708, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.05496633450123592, enabled: true}
history:
  - [0, 6.751606492250157, 0.10165681099529195, 0.7067731434969997, 0, 89, 1, 6, 10, 0]
  - [1, 7.982155782135307, 0.3124502121958062, 1.2136564369433425, 0, 133, 1, 6, 10, 0]
  - [2, 9.998735426506189, 0.6231846212034458, 1.7876768941062242, 0, 297, 1, 6, 10, 0]
  - [3, 10, 1.3499708379155444, 2.399010901730126, 0, 336, 1, 6, 10, 0]
  - [4, 10, 2.0624810711091808, 2.7268106541138906, 0, 400, 1, 6, 10, 0]
  - [5, 10, 1.7044840077133854, 2.4792549891760896, 0, 500, 1, 6, 10, 0]
  - [6, 10, 2.0033432052021105, 2.676294794941297, 0, 600, 1, 6, 10, 0]
  - [7, 10, 1.9449545900035217, 2.492225976709753, 0, 700, 1, 6, 10, 0]
  - [8, 10, 2.2387906802632087, 2.4460697004109297, 0, 800, 1, 6, 10, 0]
  - [9, 10, 2.28794575712129, 2.598811055843048, 0, 900, 1, 6, 10.01, 0.01]
  - [10, 10, 2.3402864852263137, 3.0289275180749082, 0, 1000, 1, 6, 9.96, 0.02]
  - [11, 10, 2.2324495736467003, 2.828427217688202, 0, 1100, 1, 6, 9.93, 0]
  - [12, 10, 2.042249616142141, 2.961463817503463, 0, 1200, 1, 6, 9.88, 0]
  - [13, 10, 2.3160266769795763, 3.00266815621245, 0, 1300, 1, 6, 9.8, 0]
  - [14, 10, 2.281946278700376, 2.9415460271412988, 0, 1400, 1, 6, 9.67, 0]
  - [15, 10, 2.233014869400808, 3.0068750887205713, 0, 1500, 1, 6, 9.66, 0]
  - [16, 10, 2.3096876094598517, 3.2041805382861943, 0, 1600, 2, 6, 9.52, 0]
  - [17, 10, 2.8168060863911637, 2.993813806361972, 0, 1700, 1, 6, 9.53, 0]
  - [18, 10, 2.7577847775350564, 3.299900785328917, 0, 1800, 2, 6, 9.39, 0.01]
  - [19, 10, 2.705659478346472, 3.293562600796997, 0, 1900, 1, 6, 9.24, 0]
  - [20, 10, 2.4062328095650845, 3.165428360668122, 0, 2000, 1, 6, 9.26, 0]
  - [21, 10, 1.9893535058867569, 2.686908324273505, 0, 2100, 1, 6, 9.29, 0]
  - [22, 10, 2.158110618168107, 2.8261922968152327, 0, 2200, 2, 6, 9.23, 0]
  - [23, 10, 2.5220175495005708, 3.2968660876132545, 0, 2300, 1, 6, 9.16, 0]
  - [24, 10, 2.088191991526636, 2.7996367334560945, 0, 2400, 1, 6, 9.25, 0]
  - [25, 10, 2.186025671903313, 2.8614230340617284, 0, 2500, 1, 6, 9.27, 0]
  - [26, 10, 2.4097356947961073, 3.0226056117433093, 0, 2600, 1, 6, 9.31, 0]
  - [27, 10, 1.7925969005374158, 2.559346087132238, 0, 2700, 1, 6, 9.3, 0]
  - [28, 10, 2.162314025202873, 2.872936734189754, 0, 2800, 1, 6, 9.34, 0.01]
  - [29, 10, 2.8777781967608007, 3.381323902745469, 0, 2900, 1, 6, 9.42, 0.06]
  - [30, 10, 2.773506357969053, 3.298756389834033, 0, 3000, 1, 6, 9.47, 0.11]
  - [31, 10, 2.6060761167173996, 3.1934738690705577, 0, 3100, 1, 6, 9.35, 0.07]
  - [32, 10, 2.8464320392651516, 3.5145997758447907, 0, 3200, 1, 6, 9.28, 0.02]
  - [33, 10, 2.819904765547818, 3.5007570460176938, 0, 3300, 1, 6, 9.25, 0]
  - [34, 10, 2.3474261304008768, 3.230977234365879, 0, 3400, 2, 6, 9.27, 0]
  - [35, 10, 2.394012398236169, 3.2682560432057715, 0, 3500, 3, 6, 9.36, 0]
  - [36, 10, 2.3919538136556633, 2.754728470668888, 0, 3600, 2, 6, 9.14, 0]
  - [37, 10, 2.7485816550521434, 3.524839765125939, 0, 3700, 3, 6, 9.07, 0]
  - [38, 10, 2.416501781910664, 3.2093543146321286, 0, 3800, 1, 6, 9.24, 0]
  - [39, 10, 1.6326209644762995, 2.617694362489241, 0, 3900, 2, 6, 9.32, 0]
  - [40, 10, 2.2239098911929784, 2.969155521963183, 0, 4000, 2, 6, 9.25, 0]
  - [41, 10, 3.373264753099066, 3.779530905115293, 0, 4100, 1, 6, 9.69, 0]
  - [42, 10, 3.673899656118499, 3.8225444176862315, 0, 4200, 1, 6, 9.85, 0]
  - [43, 10, 3.158103958647902, 3.714338065714271, 0, 4300, 2, 6, 9.63, 0]
  - [44, 10, 2.7471550750441924, 3.656434229039729, 0, 4400, 2, 6, 9.44, 0]
  - [45, 10, 2.414962832608625, 3.304351900118, 0, 4500, 2, 6, 9.52, 0]
  - [46, 10, 2.6024394932088155, 3.461463270133715, 0, 4600, 2, 6, 9.53, 0]
  - [47, 10, 3.243397217451632, 3.650747895294737, 0, 4700, 3, 6, 9.46, 0]
  - [48, 10, 2.8430748408295665, 3.568354005214414, 0, 4800, 2, 6, 9.68, 0]
  - [49, 10, 4.295244663962616, 3.706849359314535, 0, 4900, 2, 6, 9.27, 0]
  - [50, 10, 3.1699759287882965, 3.9278911547370976, 0, 5000, 1, 6, 9.14, 0]
  - [51, 10, 3.0814669483100694, 3.667128824778335, 0, 5100, 1, 6, 9.32, 0]
  - [52, 10, 3.115351993014567, 3.7184542292300913, 0, 5200, 1, 6, 9.33, 0]
  - [53, 10, 3.999788219076527, 4.0338163829961315, 0, 5300, 1, 6, 9.52, 0]
  - [54, 10, 3.667235322184153, 3.845672703676238, 0, 5400, 1, 6, 9.39, 0]
  - [55, 10, 4.317806517338538, 3.9243112805465166, 0, 5500, 1, 6, 9.32, 0]
  - [56, 10, 4.446293399068592, 4.050364433135975, 0, 5600, 1, 6, 9.26, 0.01]
  - [57, 10, 4.358548429751765, 4.240728064752075, 0, 5700, 1, 6, 9.41, 0]
  - [58, 10, 3.766208321551779, 4.159540003208798, 0, 5800, 2, 6, 9.31, 0.01]
  - [59, 10, 4.098663590136324, 3.995518663204845, 0, 5900, 1, 6, 9.18, 0]
  - [60, 10, 3.7045694565195957, 3.8780319928277285, 0, 6000, 1, 6, 9.25, 0]
  - [61, 10, 4.239807851391996, 4.182638282396925, 0, 6100, 1, 6, 9.41, 0.01]
  - [62, 10, 3.49393162241911, 4.084102991291136, 0, 6200, 2, 6, 9.39, 0.04]
  - [63, 10, 3.5617721909984694, 3.8466472682177897, 0, 6300, 2, 6, 9.41, 0]
  - [64, 10, 3.8549679013906903, 3.7119617247101213, 0, 6400, 3, 6, 9.32, 0]
  - [65, 10, 3.5069651388491883, 4.01852514486479, 0, 6500, 2, 6, 9.33, 0]
  - [66, 10, 4.437004526682034, 4.0656139019344595, 0, 6600, 1, 6, 9.65, 0]
  - [67, 10, 2.899538044007662, 3.597328501832102, 0, 6700, 2, 6, 9.64, 0]
  - [68, 10, 3.1238138832411058, 3.7274167092976653, 0, 6800, 2, 6, 9.53, 0]
  - [69, 10, 4.233500834351136, 4.005182424906198, 0, 6900, 1, 6, 9.68, 0]
  - [70, 10, 3.492453001065325, 3.8018739692348857, 0, 7000, 2, 6, 9.8, 0]
  - [71, 10, 3.2300941022885086, 3.343157619439487, 0, 7100, 2, 6, 9.8, 0]
  - [72, 10, 4.944863989016218, 4.173429569538309, 0, 7200, 2, 6, 9.82, 0]
  - [73, 10, 4.566503911118461, 4.032678781007616, 0, 7300, 2, 6, 9.51, 0]
  - [74, 10, 4.757535086427938, 3.986451639937735, 0, 7400, 2, 6, 9.71, 0]
  - [75, 10, 4.96388389577045, 3.973284023725286, 0, 7500, 1, 6, 9.91, 0]
  - [76, 10, 5.324181396657805, 4.104894547591648, 0, 7600, 2, 6, 9.82, 0]
  - [77, 10, 4.903529956749826, 4.3847457608854965, 0, 7700, 2, 6, 9.39, 0]
  - [78, 10, 3.4236107229431343, 3.920075112316203, 0, 7800, 2, 6, 9.29, 0]
  - [79, 10, 3.451138676644698, 3.7353479538959555, 0, 7900, 2, 6, 9.23, 0]
  - [80, 10, 2.891623229458781, 3.5150070518541003, 0, 8000, 2, 6, 9.32, 0]
  - [81, 10, 3.584534449461929, 3.6203330833388834, 0, 8100, 2, 6, 9.31, 0]
  - [82, 10, 2.939717324566057, 3.5113499254377953, 0, 8200, 2, 6, 9.6, 0]
  - [83, 10, 3.2562557633257354, 3.4068134836499766, 0, 8300, 2, 6, 9.6, 0]
  - [84, 10, 3.4271654736439974, 3.868025271195576, 0, 8400, 3, 6, 9.63, 0]
  - [85, 10, 3.3303352154491366, 3.730582054053041, 0, 8500, 2, 6, 9.85, 0]
  - [86, 10, 3.598113215808873, 4.112371065365239, 0, 8600, 3, 6, 9.85, 0]
  - [87, 10, 3.565238576493122, 4.037250113997971, 0, 8700, 2, 6, 9.92, 0]
  - [88, 10, 4.052979170571685, 4.150001691910086, 0, 8800, 3, 6, 10, 0]
  - [89, 10, 3.6281628453704102, 4.088666613762746, 0, 8900, 3, 6, 10, 0]
  - [90, 10, 4.113499829131795, 4.198891225556892, 0, 9000, 3, 6, 10, 0]
  - [91, 10, 3.9708005370236195, 3.9653516082650953, 0, 9100, 3, 6, 10, 0]
  - [92, 10, 3.15532756487732, 3.640159533291102, 0, 9200, 4, 6, 10, 0]
  - [93, 10, 3.092229830462904, 3.832392842426715, 0, 9300, 3, 6, 10, 0]
  - [94, 10, 3.1730933114684494, 3.774708723492119, 0, 9400, 4, 6, 10, 0]
  - [95, 10, 3.8833899652703594, 3.9264474962048506, 0, 9500, 5, 6, 10, 0]
  - [96, 10, 2.6889545296571766, 3.49851094755895, 0, 9600, 4, 6, 10, 0]
  - [97, 10, 1.940259515357057, 2.70176687231326, 0, 9700, 4, 6, 10, 0]
  - [98, 10, 3.6307908312608412, 3.894636321732474, 0, 9800, 6, 6, 10, 0]
  - [99, 10, 2.566255455464518, 3.611707375136567, 0, 9900, 5, 6, 10, 0]
# checksum fnv1a64 49e131f72f831899
