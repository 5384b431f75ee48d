taugait_checkpoint: 1
generation: 3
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

rng: 5516080491113274528 15474334131592023661 15549264035708002903 17010896101483862579 17538220454000954629 2115284880146552557 3640128718767083093 8525842720352450775 11893680821727754192 5495943649928077598 11215945033102474382 5527557551160226098 12099153047121009661 3844430339102412356 11304661877266289177 9153334531425453933 16575222867504214399 3027103748528062131 2066913986093561799 14211838880530420456 15424189234963893918 3503539789502305817 4617116078000037781 1251794154827708945 7039834566939258401 8215897041183869297 2236728218186731089 11923943684680203703 529804331268272642 3362889477417695648 297312325351618432 890743634950265440 408296294414624294 16112823589420412924 2927112769519872836 15373205524732253178 9245683958999581029 4512397754958786079 14024304052940459040 5210569441727775680 12174587246450318426 4010691602846932663 1829350922452762628 1438687247759573329 3573018173493015017 4472872684779803105 18199885106691501819 3593512366256564017 12744884672753597155 11788130959461217667 11405482894368047075 16214224266532862527 4680605599876431964 10783379611380653663 2786401278758345821 14106639963636882836 7729747666638795261 8549815034111794147 13615570040707712443 6540989625503958685 10045424540991431311 2136426155788389250 1300528551952252138 10209952492962138887 14792222341761900736 15583942540079284855 17370259164073679510 1589684727907442403 16739815915263825802 17270136878846622403 3188709994262654223 8577289828207360190 17705836580037072662 5564397238949493456 12936659421070336454 16966771204072009330 9202851172256977871 8908744989865864920 15753337081818312877 12437445235919756995 11497068382634203704 18256674101542566484 7671652545217357763 788292329956424780 7488157901403824353 10076436994075089313 1443619736853351118 15770644447124699979 3326385809581057565 2923871356922249929 7925552435255982313 9269656285466068386 4216791834786930812 13023632489830292842 10278497448564573473 9097108269034178714 15411829195917782596 14602852625276714673 13085084851121641893 8388965715177324970 14525797810704884386 16048172166449864732 2686309864931772312 1664183974045278334 11214239809445808798 777436821711667343 11536822708515914910 4472955092043333554 1197923472085318085 2832275390456929072 11678745181292609051 16046906403237064197 3079260568769776921 11977879709661076790 7785394634329612396 10040896669917896034 9629554683269304944 13299584838025950638 14258880228220257166 8165662010904651462 3956621148178267894 7414903221845653734 845118924052019772 16038614148945416764 12709204368324374755 11920293822201412643 3036667172095906511 2002621479969459879 16221766966486556012 1184214410562365943 14899412377643180075 15586409397807570425 9318068137891926048 5423754736071767497 5000238029619061588 93217129570457204 3810888713476331480 16439974905540161063 10862874219057051590 5639072312198982210 1512881737319038746 2211112221827599671 6643420758592189710 13181509904363074865 12633814926325460570 758033864826094877 11976756759522679340 9857235853908756061 1391517230452774302 7321525445035726736 6443005695372818348 10392409658679396691 11784246121737777957 11802895731287636633 14926480193889652060 6381753341517787549 8608431224646421997 12130273087914722325 6229917943047427024 18164551056824500530 3921604839197653610 607200042539831944 2765993309961864555 17605575667815953156 17818784177660085925 4112865457084359011 9741554109983622816 2730228209605811904 8971984012641072261 13182909251734245879 7069900151593485603 4796511592866377942 3219269179731431728 2876209670404815302 7285467956222979601 17183216152774359598 15678743440672017777 18074784335884569365 1138377768530818899 10929819826743714351 5352134390079186453 2957891222780895163 17667570871259111977 2972566406888040178 11018994367775914532 3362733374698308445 1826523133238684358 778600853600576809 16831620854381679970 6187837439309846469 4937079940824098940 1510284857447671728 8885242588017209190 2621223654140735518 4810590687983173358 9456147731953644159 13128858846527497440 17823631344130458532 5488304770052696782 11453874539794479568 14480960958766351393 13767013487720189489 4821007636062367710 1194621896098704429 4834911119298632458 14270497071065662987 3665594228553576886 17261016090756846613 16660221174266964666 8911846462605448365 14307306384304011418 13135995895159248514 6638836251708279354 16029517850511933757 13495534966187944833 17465970211279078646 9576337353517491091 2002440864825195183 3281819516652312152 896516614622554723 16790133158802650944 18174838227398063550 7621208845721484570 7885914261380712138 8912403996587752868 16924338299468513826 16061565433148332287 9201659603118214197 13566147697807940814 2458607188469108461 15683713269994703872 1710089739272952478 5801444080067894270 8798881220383950520 5174728035374810576 6621156965801021665 718886703798799511 9791185546265585708 8836767113133145029 5503834453402422062 980708942465652175 5826136178186577051 12904864127572315418 3998884903131421254 2672637530468151859 16098312526306472984 14304688712494430189 11170239035605487999 3462005686760993818 16054401000453571800 14788605949943714330 17772355089941399297 13331350455632112940 15384327895370156887 10007127077476571850 14488579675226723957 10811574185949540763 15303942906657877637 9886666614911098533 2830967496958696291 17992970246341089770 13564556870836431368 13978763321351839000 15206395199600411337 6880720723532334903 13015994994374773103 1042758257173815977 2592088046828764051 17750975435008354310 16679521799159481977 16434920269865044866 4310572074091853746 7076689366480995334 10237431471847433999 12453891583076835690 4769364750944876984 12900778008878961746 6572873686928807311 15251440219996411179 16839605299441414732 17539636513849008495 10636475354203990509 3587890647758933863 11470060797822282227 12242908136468570246 1508756391645153855 11156527434140404705 1959623556994494135 12243863966995608362 16061736390952823124 11649386330256855190 3138929303341365724 9879287810331137690 2933742395577121902 8063174694463108739 3112327828632509501 4347462498541447395 9592992409683961177 16878230509701731863 3447001369927796472 15429261393183230352 9347836837902385446 14465370578430325573 601403179370332937 7353706106821191536 12231590716048424949 1441350718078280918 8777627573711527435 3315864517676518103 7692869370067223501 2122935791877149018 3798932902951395277 124
next_genome_id: 400
next_species_id: 1
threshold: 6
innovations:
  next_node: 7
  next_innovation: 10
  connections: [[0, 5, 0], [0, 6, 5], [1, 5, 1], [1, 6, 6], [2, 5, 2], [2, 6, 7], [3, 5, 3], [3, 6, 8], [4, 5, 4], [4, 6, 9]]
  splits: []
genomes:
  - id: 300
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
      - {innovation: 0, source: 0, target: 5, weight: -0.7479012403336578, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.08456040336317128, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9454651170222639, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6338418243892112, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.028565433967294, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8316227492753752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3518301541956943, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2814520629210252, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5759883266718433, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18835264206601376, enabled: true}
  - id: 301
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7479012403336578, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.33697830008833574, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2978943265409508, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7704874643060038, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.028565433967294, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2047824307527053, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3518301541956943, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5789854369805774, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5759883266718433, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6469801910582635, enabled: true}
  - id: 302
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.43082811214990135, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.08257525489898043, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2850313707812969, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6090650452980755, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.16285612706633557, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.126369775882919, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5603415410500877, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.597796518724921, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5804680352945744, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3114849508420654, enabled: true}
  - id: 303
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5173026540400059, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4010539772974473, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9322441331365467, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6338418243892112, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2506792951236239, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2627129091208933, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5725640155534522, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7460093440404494, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5759883266718433, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18835264206601376, enabled: true}
  - id: 304
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3967930054588662, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9367543060639414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0636500528421966, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.991138634980288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6576252676002206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.129308690704103, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.936374333398607, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9820448500368839, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2193112666479411, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9865908491008182, enabled: true}
  - id: 305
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
      - {innovation: 0, source: 0, target: 5, weight: -0.8991586978955513, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.32783534802496084, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9454651170222639, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6338418243892112, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5560953859050208, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.07973774655037891, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7225614978493138, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3360439065481353, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5759883266718433, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8508240854914942, enabled: true}
  - id: 306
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
      - {innovation: 0, source: 0, target: 5, weight: -0.4802773510742939, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6871023232871329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7729637609863511, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.991138634980288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6576252676002206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9257139068982486, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.936374333398607, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8662722179821291, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.04155926658295, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.87713380850503, enabled: true}
  - id: 307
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
      - {innovation: 0, source: 0, target: 5, weight: -1.0651828882258005, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5642049259852108, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5043136870246747, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.31451576131286907, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9620691288562981, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.042660677534117175, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7670952368447406, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9314221078145906, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3097201393131204, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5805805607974632, enabled: true}
  - id: 308
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.40475409994745254, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2908498667631043, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8358577641713032, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.09973631839585456, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.070495402916755, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6834138124309679, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7225614978493138, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3360439065481353, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5811297463551575, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11369995245652031, enabled: true}
  - id: 309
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
      - {innovation: 0, source: 0, target: 5, weight: -1.0651828882258005, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3736889613488416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5043136870246747, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1737841315917212, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.002720699873276, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.042660677534117175, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.35741835086096, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2842753889054277, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3097201393131204, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9109592316820256, enabled: true}
  - id: 310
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
      - {innovation: 0, source: 0, target: 5, weight: -0.8991586978955513, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5798839176387536, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5442644220247026, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.09973631839585456, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.15921154324430817, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6572681319188829, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5468056063993623, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3360439065481353, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5811297463551575, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6214948154539359, enabled: true}
  - id: 311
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
      - {innovation: 0, source: 0, target: 5, weight: -0.5173026540400059, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4010539772974473, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9322441331365467, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.35699920432723964, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.05802834510078014, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2627129091208933, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5725640155534522, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7460093440404494, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.26885509616185566, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7403365393289263, enabled: true}
  - id: 312
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4802773510742939, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2706072218424444, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3169799926334955, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8517424229618027, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7574356352686042, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.24123344849199313, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.807815153958898, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8662722179821291, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7025235303835045, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.06561773136118076, enabled: true}
  - id: 313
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
      - {innovation: 0, source: 0, target: 5, weight: -1.436456614657739, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20722944451045106, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3169799926334955, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.46385559226458395, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9620691288562981, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.042660677534117175, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5763200834790808, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8538178912302214, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.695187903334429, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4737636167653834, enabled: true}
  - id: 314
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
      - {innovation: 0, source: 0, target: 5, weight: -0.8991586978955513, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5321396825658953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.18850125934238204, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9935249789753178, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4150806567232546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1795112355765822, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.90052444101771, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7783524675920988, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1103643188073096, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5500497981607326, enabled: true}
  - id: 315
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
      - {innovation: 0, source: 0, target: 5, weight: -0.8991586978955513, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9367543060639414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2525732136750013, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.47594197995754106, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6576252676002206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2455554055125191, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7225614978493138, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8662722179821291, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.05327098344206038, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9865908491008182, enabled: true}
  - id: 316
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
      - {innovation: 0, source: 0, target: 5, weight: -1.0651828882258005, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.12091624948066815, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.16493449160728602, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1737841315917212, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5470306569673533, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3170130527940369, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7670952368447406, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9314221078145906, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.22934307952209942, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5805805607974632, enabled: true}
  - id: 317
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5606965534350841, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7574541941122752, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35386461687653337, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7180105328574973, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.26986445979203677, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4168785599830144, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.37686638511004955, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.39331247502892186, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.37221987104805715, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3847294316862657, enabled: true}
  - id: 318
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
      - {innovation: 0, source: 0, target: 5, weight: 0.7733775094387707, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5321396825658953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3388296414430535, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9915516924728983, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1612256756967356, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3177584129902917, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8658323906624503, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12481282238528302, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3303701708452238, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3114849508420654, enabled: true}
  - id: 319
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
      - {innovation: 0, source: 0, target: 5, weight: -0.8991586978955513, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4010539772974473, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3169799926334955, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3113464246790023, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4150806567232546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2627129091208933, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5725640155534522, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.39331247502892186, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.20624846721208717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7815971393707034, enabled: true}
  - id: 320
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
      - {innovation: 0, source: 0, target: 5, weight: -0.8276751196256185, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9367543060639414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4348076098526512, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1914976847950314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6576252676002206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1069228336827004, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6824171577769236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7783524675920988, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1103643188073096, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9865908491008182, enabled: true}
  - id: 321
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0651828882258005, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2665217218911566, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.16493449160728602, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.192946726641124, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5470306569673533, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5039699082349234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7670952368447406, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7783524675920988, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4931762482302098, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.40374074028507134, enabled: true}
  - id: 322
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8276751196256185, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.22320388255586054, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3169799926334955, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.361707206293371, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.28311573295667736, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2455554055125191, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.936374333398607, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2649695900553318, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2868290356880987, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9865908491008182, enabled: true}
  - id: 323
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.078358982054143, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.12091624948066815, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4570211545466969, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1737841315917212, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9620691288562981, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.042660677534117175, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7676435581389994, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9602231871766553, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3097201393131204, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11369995245652031, enabled: true}
  - id: 324
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.711667669562489, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5321396825658953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3169799926334955, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3494733599330306, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4150806567232546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6572681319188829, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.45207618335578775, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8662722179821291, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.20624846721208717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.41816064226408933, enabled: true}
  - id: 325
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8991586978955513, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1161569724758913, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8443324605829847, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9935249789753178, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5560953859050208, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6572681319188829, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7225614978493138, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.39331247502892186, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3585487077851327, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8282388884646739, enabled: true}
  - id: 326
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8991586978955513, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3327480987234328, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3169799926334955, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9935249789753178, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47365626605921274, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9966376744519339, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.01314559416233374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8854868024569027, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5759883266718433, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8282388884646739, enabled: true}
  - id: 327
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
      - {innovation: 0, source: 0, target: 5, weight: -0.8276751196256185, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9367543060639414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3388296414430535, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.61702179815758, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6576252676002206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2455554055125191, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4031862063953995, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7642736035419091, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2868290356880987, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7595934639300432, enabled: true}
  - id: 328
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9182862115094413, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20610936963490634, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.28794488043864114, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1809018585377251, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7547724103739459, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.959652783031335, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.90052444101771, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.28657000538050004, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.02336715655511279, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5092896333596526, enabled: true}
  - id: 329
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9495849348891412, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.10454391762769322, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3388296414430535, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9915516924728983, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6576252676002206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.129308690704103, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.388323559145339, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7642736035419091, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3303701708452238, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.47722875017757715, enabled: true}
  - id: 330
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4802773510742939, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8807675781892782, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7966412910721439, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06779926263193997, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5153568884695154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.24123344849199313, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25297165550539125, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9957015297984282, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2190292581428706, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.25656834563117326, enabled: true}
  - id: 331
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
      - {innovation: 0, source: 0, target: 5, weight: -1.6559850427049616, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.35698918536296076, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3169799926334955, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.991138634980288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6576252676002206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2455554055125191, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.936374333398607, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8662722179821291, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5353477242892137, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9865908491008182, enabled: true}
  - id: 332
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
      - {innovation: 0, source: 0, target: 5, weight: -0.07730899593383009, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2665217218911566, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.18850125934238204, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6761465146427995, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5560953859050208, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6572681319188829, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8383882668743925, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7783524675920988, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5811297463551575, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11369995245652031, enabled: true}
  - id: 333
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5606965534350841, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5885577125153458, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3169799926334955, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.35113982368402386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2800928083420445, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6572681319188829, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.23285921085843964, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7460093440404494, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19454754291042775, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8282388884646739, enabled: true}
  - id: 334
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
      - {innovation: 0, source: 0, target: 5, weight: -0.5173026540400059, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.10026150640190262, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2067988580870694, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.13026805806753494, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.42406114479880197, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09743220696613136, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.16693650745103927, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7460093440404494, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5811297463551575, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11369995245652031, enabled: true}
  - id: 335
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5173026540400059, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8511767214056836, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2780740929679615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9935249789753178, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4150806567232546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6572681319188829, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.04428327261741083, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6524453053247637, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.20624846721208717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1268569853151942, enabled: true}
  - id: 336
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0651828882258005, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4010539772974473, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.16493449160728602, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3113464246790023, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.02440651308583014, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2627129091208933, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7670952368447406, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5520873131203812, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19454754291042775, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5805805607974632, enabled: true}
  - id: 337
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8246076556892302, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2908498667631043, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8443324605829847, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.09973631839585456, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3232698390686959, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2627129091208933, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7225614978493138, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9614002523237094, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1785670603235288, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11369995245652031, enabled: true}
  - id: 338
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
      - {innovation: 0, source: 0, target: 5, weight: -0.8991586978955513, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.10454391762769322, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3169799926334955, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9935249789753178, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4150806567232546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5849666643498366, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.90052444101771, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1444763501821247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.44449877719238834, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.578731717249271, enabled: true}
  - id: 339
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7003303144887817, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2665217218911566, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9546586402727901, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7828228899376312, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09596447924255869, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1130625896498914, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4161392456490026, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1679781710456028, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8527909446713093, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5500497981607326, enabled: true}
  - id: 340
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
      - {innovation: 0, source: 0, target: 5, weight: -1.0651828882258005, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.031013874921973328, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6434264913921595, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1737841315917212, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4631633582832452, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7366279452893888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8969931357675426, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9314221078145906, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5147939862472395, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6362501013811451, enabled: true}
  - id: 341
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7187612113667783, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5321396825658953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09356204536629822, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9935249789753178, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9399570850430563, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7484342785731785, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8383917117820505, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.573928018987672, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2868290356880987, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8282388884646739, enabled: true}
  - id: 342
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
      - {innovation: 0, source: 0, target: 5, weight: -1.0651828882258005, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.12091624948066815, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.16493449160728602, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0827347173887556, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5560953859050208, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6572681319188829, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7670952368447406, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3360439065481353, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5811297463551575, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5805805607974632, enabled: true}
  - id: 343
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8783223896421607, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2665217218911566, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3923001011155481, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7828228899376312, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4150806567232546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.46942657642738994, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9268846422079008, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.893922164073636, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.20624846721208717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.147535398230755, enabled: true}
  - id: 344
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8276751196256185, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20610936963490634, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3036435380354513, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1809018585377251, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7547724103739459, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8416480945059621, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6114970500440369, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.28657000538050004, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12146637843720881, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5092896333596526, enabled: true}
  - id: 345
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5606965534350841, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9367543060639414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8443324605829847, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3113464246790023, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.26986445979203677, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2455554055125191, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08074747810669802, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7460093440404494, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13047807482080573, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3847294316862657, enabled: true}
  - id: 346
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3866205729922134, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3912541061795996, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.42140899519317426, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3113464246790023, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47365626605921274, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8318163859371532, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7225614978493138, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8854868024569027, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5759883266718433, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7403365393289263, enabled: true}
  - id: 347
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3471607350294905, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7352746214022143, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.18850125934238204, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4812573858650284, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09596447924255869, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8964668356190033, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7897006160234366, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5018813523108303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.42720257368977405, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1022250546366938, enabled: true}
  - id: 348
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
      - {innovation: 0, source: 0, target: 5, weight: -0.8276751196256185, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5321396825658953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3169799926334955, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.637983630032107, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3539839038458214, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.912565336790643, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5788040970267554, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8662722179821291, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.20624846721208717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.17411857448712942, enabled: true}
  - id: 349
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
      - {innovation: 0, source: 0, target: 5, weight: -0.7479012403336578, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.08456040336317128, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8443324605829847, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4547044630620378, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.028565433967294, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8316227492753752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7225614978493138, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3360439065481353, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5811297463551575, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18835264206601376, enabled: true}
  - id: 350
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5173026540400059, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.33697830008833574, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8443324605829847, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3113464246790023, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.14270493961592928, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2861751101938753, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3593600718368601, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.56724860470406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5759883266718433, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7403365393289263, enabled: true}
  - id: 351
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
      - {innovation: 0, source: 0, target: 5, weight: -0.39588207607636994, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3327480987234328, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.42140899519317426, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3494733599330306, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5621957265493613, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8318163859371532, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7225614978493138, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8662722179821291, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5759883266718433, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.41816064226408933, enabled: true}
  - id: 352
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
      - {innovation: 0, source: 0, target: 5, weight: -0.5606965534350841, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0707420390927367, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9454651170222639, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3113464246790023, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8885458910426811, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2627129091208933, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6427553470221976, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8854868024569027, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19454754291042775, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3847294316862657, enabled: true}
  - id: 353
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
      - {innovation: 0, source: 0, target: 5, weight: -0.8991586978955513, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4010539772974473, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8443324605829847, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3113464246790023, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.26986445979203677, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6572681319188829, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.90052444101771, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7460093440404494, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19454754291042775, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2612195500382375, enabled: true}
  - id: 354
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.099221922402735, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3327480987234328, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.23098951861123876, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7828228899376312, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.36428412383852815, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1130625896498914, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.018933250232599, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8854868024569027, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5759883266718433, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7403365393289263, enabled: true}
  - id: 355
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9689833964904611, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0227328086857144, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.18850125934238204, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7704874643060038, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.028839836205902886, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2627129091208933, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.03363955175466071, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5018813523108303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6930927797959832, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1268569853151942, enabled: true}
  - id: 356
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
      - {innovation: 0, source: 0, target: 5, weight: -0.872028626183865, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5321396825658953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9322441331365467, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3494733599330306, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6393400504601224, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2466719875661939, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5725640155534522, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8662722179821291, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15800761448174971, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7403365393289263, enabled: true}
  - id: 357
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
      - {innovation: 0, source: 0, target: 5, weight: -0.7092237075920155, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.12091624948066815, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.16493449160728602, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2168411376267376, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5621957265493613, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7366279452893888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7670952368447406, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7097995291286292, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5147939862472395, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5805805607974632, enabled: true}
  - id: 358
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
      - {innovation: 0, source: 0, target: 5, weight: -0.23712454671314664, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.08456040336317128, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9454651170222639, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6338418243892112, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6576252676002206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8316227492753752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3518301541956943, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2814520629210252, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3303701708452238, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3114849508420654, enabled: true}
  - id: 359
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7479012403336578, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2665217218911566, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9454651170222639, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6338418243892112, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1359173489791015, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8316227492753752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3518301541956943, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.06030610276784698, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1103643188073096, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18835264206601376, enabled: true}
  - id: 360
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5277168161733563, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5642049259852108, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9454651170222639, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6090650452980755, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8885458910426811, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6572681319188829, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5603415410500877, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8854868024569027, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5759883266718433, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3114849508420654, enabled: true}
  - id: 361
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
      - {innovation: 0, source: 0, target: 5, weight: -0.12398738660791947, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.12091624948066815, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7729637609863511, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06779926263193997, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5153568884695154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.24123344849199313, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25297165550539125, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.42054788567620105, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3097201393131204, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7403365393289263, enabled: true}
  - id: 362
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
      - {innovation: 0, source: 0, target: 5, weight: -0.9182862115094413, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20610936963490634, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.28794488043864114, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3113464246790023, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7547724103739459, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8416480945059621, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.700747571178297, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7967311267657926, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5759883266718433, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5092896333596526, enabled: true}
  - id: 363
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9425100483799831, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.12091624948066815, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5043136870246747, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3113464246790023, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.27814028046690265, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2627129091208933, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.198120287072114, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7604650523720639, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.26885509616185566, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7490422716625558, enabled: true}
  - id: 364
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
      - {innovation: 0, source: 0, target: 5, weight: -0.8276751196256185, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5321396825658953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8650666927122144, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9283537112532079, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6576252676002206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09206299278431684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.19801707103665767, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8662722179821291, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.20624846721208717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3710224691144034, enabled: true}
  - id: 365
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
      - {innovation: 0, source: 0, target: 5, weight: -1.005682138080534, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3668002117299425, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6368255461289793, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.09973631839585456, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4575024543815949, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6572681319188829, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.90052444101771, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.05228768650805149, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5811297463551575, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7905756007697563, enabled: true}
  - id: 366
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
      - {innovation: 0, source: 0, target: 5, weight: -0.8358490028479455, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5642049259852108, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9454651170222639, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.36472568593752, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5465351588886285, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18228160201373356, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2911089189422662, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10530645180939391, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12366662516784149, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.41816064226408933, enabled: true}
  - id: 367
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
      - {innovation: 0, source: 0, target: 5, weight: -0.5173026540400059, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.33697830008833574, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2542939324477305, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7704874643060038, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.26986445979203677, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2627129091208933, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7481337373735805, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.14336515591597554, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6930927797959832, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1262212001800918, enabled: true}
  - id: 368
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.284078058138288, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.737416709165212, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3283661400889895, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3494733599330306, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0314132330810928, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.129308690704103, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7225614978493138, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9171529586661734, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.20624846721208717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.04651144606305324, enabled: true}
  - id: 369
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
      - {innovation: 0, source: 0, target: 5, weight: -0.5173026540400059, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7858046379026165, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9322441331365467, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3113464246790023, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6393400504601224, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2627129091208933, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5725640155534522, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2829419980064256, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.26885509616185566, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7403365393289263, enabled: true}
  - id: 370
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9182862115094413, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20610936963490634, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.28794488043864114, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1809018585377251, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7547724103739459, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6786783449167639, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.90052444101771, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.28657000538050004, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7071925906621115, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5092896333596526, enabled: true}
  - id: 371
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8991586978955513, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5321396825658953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3169799926334955, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8517424229618027, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4150806567232546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3417020295995283, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5788040970267554, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.39331247502892186, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.20624846721208717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6214948154539359, enabled: true}
  - id: 372
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8443435859661914, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5817967690962653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.18850125934238204, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8010828895388633, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.27472582970834486, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1130625896498914, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6824171577769236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7783524675920988, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.20624846721208717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5500497981607326, enabled: true}
  - id: 373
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
      - {innovation: 0, source: 0, target: 5, weight: -1.3419157557247647, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.12091624948066815, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0365842271177335, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1259766632776698, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9620691288562981, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7366279452893888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7670952368447406, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9314221078145906, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5147939862472395, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5805805607974632, enabled: true}
  - id: 374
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
      - {innovation: 0, source: 0, target: 5, weight: 1.5277168161733563, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.01148978836684389, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9454651170222639, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8627791978865957, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8885458910426811, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18228160201373356, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7731103138098571, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8854868024569027, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5759883266718433, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18835264206601376, enabled: true}
  - id: 375
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8276751196256185, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.48034377398593503, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3169799926334955, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.991138634980288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9620691288562981, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.28642369880461127, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.936374333398607, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9314221078145906, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3097201393131204, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5805805607974632, enabled: true}
  - id: 376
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
      - {innovation: 0, source: 0, target: 5, weight: 0.7483350413993204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.12091624948066815, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.16493449160728602, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1737841315917212, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.028565433967294, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0392903697851459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3518301541956943, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2814520629210252, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2539537686780521, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18835264206601376, enabled: true}
  - id: 377
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0651828882258005, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16601265977470153, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5043136870246747, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6338418243892112, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.028565433967294, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8316227492753752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7670952368447406, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9314221078145906, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3097201393131204, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6879559950184314, enabled: true}
  - id: 378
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
      - {innovation: 0, source: 0, target: 5, weight: -1.4434754771560203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2908498667631043, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3169799926334955, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.09973631839585456, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3539839038458214, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2627129091208933, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0141376895311003, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3360439065481353, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.20624846721208717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6214948154539359, enabled: true}
  - id: 379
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
      - {innovation: 0, source: 0, target: 5, weight: -0.4802773510742939, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8807675781892782, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7729637609863511, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06779926263193997, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8287877369974499, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.24123344849199313, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3994714740484303, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.42054788567620105, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1296172435520073, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1105884278556126, enabled: true}
  - id: 380
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3212481628132693, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5321396825658953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.22371096535423238, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5743093864780312, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4126752080399103, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8964668356190033, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1749365017367162, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8894053009422842, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.44180259032457864, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1268569853151942, enabled: true}
  - id: 381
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
      - {innovation: 0, source: 0, target: 5, weight: -0.7479012403336578, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.08456040336317128, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9454651170222639, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6338418243892112, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6550163744976454, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8930854688908119, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3518301541956943, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2814520629210252, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5759883266718433, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18835264206601376, enabled: true}
  - id: 382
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
      - {innovation: 0, source: 0, target: 5, weight: -0.8991586978955513, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5885929706571558, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8443324605829847, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8011329823895124, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5560953859050208, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2733043691360628, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7225614978493138, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3360439065481353, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5811297463551575, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11369995245652031, enabled: true}
  - id: 383
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8276751196256185, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4895036916887214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3169799926334955, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.141978768179356, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5621957265493613, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2627129091208933, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7225614978493138, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8662722179821291, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8316001979600565, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.41816064226408933, enabled: true}
  - id: 384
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
      - {innovation: 0, source: 0, target: 5, weight: -0.8276751196256185, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9367543060639414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3169799926334955, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.991138634980288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6576252676002206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2455554055125191, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7214723140507191, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.531553141620113, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07596665896626414, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9865908491008182, enabled: true}
  - id: 385
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5277168161733563, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5642049259852108, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9454651170222639, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8829465046737665, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8885458910426811, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.11039972648445456, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6427553470221976, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8854868024569027, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.44147949099043665, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18835264206601376, enabled: true}
  - id: 386
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.25900323421769034, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.33697830008833574, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.18850125934238204, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7704874643060038, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.14270493961592928, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1130625896498914, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22672576462333943, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7783524675920988, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1103643188073096, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1268569853151942, enabled: true}
  - id: 387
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
      - {innovation: 0, source: 0, target: 5, weight: -0.5173026540400059, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4010539772974473, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9322441331365467, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3113464246790023, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6393400504601224, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2627129091208933, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5725640155534522, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7460093440404494, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.26885509616185566, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7403365393289263, enabled: true}
  - id: 388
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
      - {innovation: 0, source: 0, target: 5, weight: -0.7479012403336578, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2160904659304207, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5043136870246747, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6338418243892112, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.028565433967294, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.042660677534117175, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22767375632602127, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9314221078145906, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5759883266718433, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18835264206601376, enabled: true}
  - id: 389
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
      - {innovation: 0, source: 0, target: 5, weight: -0.8276751196256185, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.08456040336317128, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9454651170222639, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3494733599330306, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4505978409820746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0721742662542704, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7225614978493138, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.36705802159105005, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5759883266718433, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.41816064226408933, enabled: true}
  - id: 390
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07730899593383009, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2908498667631043, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.18850125934238204, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7828228899376312, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.32892454894846657, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6572681319188829, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7225614978493138, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7783524675920988, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1103643188073096, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14120840631526788, enabled: true}
  - id: 391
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
      - {innovation: 0, source: 0, target: 5, weight: -0.07730899593383009, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2665217218911566, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3169799926334955, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7828228899376312, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4795559390308741, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.129308690704103, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7225614978493138, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8662722179821291, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1103643188073096, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5500497981607326, enabled: true}
  - id: 392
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
      - {innovation: 0, source: 0, target: 5, weight: 1.5277168161733563, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5321396825658953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9454651170222639, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.20872063836010235, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0177912061373013, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2627129091208933, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2305981961713488, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8662722179821291, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5759883266718433, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6214948154539359, enabled: true}
  - id: 393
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
      - {innovation: 0, source: 0, target: 5, weight: -1.0651828882258005, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.12091624948066815, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5043136870246747, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1008516016709675, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9620691288562981, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.042660677534117175, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7670952368447406, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9314221078145906, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3097201393131204, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5805805607974632, enabled: true}
  - id: 394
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
      - {innovation: 0, source: 0, target: 5, weight: -0.07730899593383009, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.08456040336317128, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9454651170222639, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6338418243892112, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09596447924255869, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1130625896498914, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3518301541956943, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2814520629210252, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1103643188073096, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5500497981607326, enabled: true}
  - id: 395
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.14575551780061158, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3327480987234328, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.42140899519317426, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3113464246790023, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6393400504601224, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2627129091208933, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7338284152247775, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7460093440404494, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21112107529640922, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7403365393289263, enabled: true}
  - id: 396
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5173026540400059, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4010539772974473, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9322441331365467, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3113464246790023, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6393400504601224, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3024101317282155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.06443252751558748, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7460093440404494, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.26885509616185566, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7403365393289263, enabled: true}
  - id: 397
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
      - {innovation: 0, source: 0, target: 5, weight: -0.8276751196256185, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9367543060639414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2741260252668124, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.991138634980288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6576252676002206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2455554055125191, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.936374333398607, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8662722179821291, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2868290356880987, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9865908491008182, enabled: true}
  - id: 398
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
      - {innovation: 0, source: 0, target: 5, weight: -1.0544394517973212, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.15016931912022824, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3169799926334955, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9935249789753178, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6576252676002206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6572681319188829, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5645668413431983, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.27011295231540056, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.20624846721208717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8282388884646739, enabled: true}
  - id: 399
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23712454671314664, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.08257525489898043, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2850313707812969, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6090650452980755, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7547724103739459, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6572681319188829, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5603415410500877, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.597796518724921, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5811297463551575, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3114849508420654, enabled: true}
species:
  - id: 0
    best_fitness: 2.8468067175749656
    last_improved: 1
    created: 0
    members: [300, 301, 302, 303, 304, 305, 306, 307, 308, 309, 310, 311, 312, 313, 314, 315, 316, 317, 318, 319, 320, 321, 322, 323, 324, 325, 326, 327, 328, 329, 330, 331, 332, 333, 334, 335, 336, 337, 338, 339, 340, 341, 342, 343, 344, 345, 346, 347, 348, 349, 350, 351, 352, 353, 354, 355, 356, 357, 358, 359, 360, 361, 362, 363, 364, 365, 366, 367, 368, 369, 370, 371, 372, 373, 374, 375, 376, 377, 378, 379, 380, 381, 382, 383, 384, 385, 386, 387, 388, 389, 390, 391, 392, 393, 394, 395, 396, 397, 398, 399]
    representative:
      id: 285
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.4802773510742939, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.5607535067407652, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.9921977457354293, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.3494733599330306, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.2232757635064011, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.129308690704103, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.7225614978493138, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.7414546293850107, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.0386391464873186, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.34825592926169796, enabled: true}
champion:
  fitness: 2.8468067175749656
  generation: 1
  genome:
    id: 145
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
      - {innovation: 0, source: 0, target: 5, weight: -0.7479012403336578, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.08456040336317128, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9454651170222639, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6338418243892112, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.028565433967294, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8316227492753752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3518301541956943, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2814520629210252, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5759883266718433, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18835264206601376, enabled: true}
history:
  - [0, 1.3598462469663368, 0.024982898226582485, 0.1755706327705922, 0, 85, 1, 6, 10, 0]
  - [1, 2.8468067175749656, 0.04240613044431091, 0.3126410292784676, 0, 145, 1, 6, 10, 0]
  - [2, 2.8468067175749656, 0.03901930158695464, 0.28936645200230504, 0, 200, 1, 6, 10, 0]
# checksum fnv1a64 10d3187b4e54f739
