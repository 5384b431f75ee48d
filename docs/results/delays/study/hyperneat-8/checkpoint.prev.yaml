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

rng: 9411467599339964679 499464286608758188 13897445509249066750 275976712166385827 15659811963033553134 2502924637055444639 13884122836409621795 14779223897242112732 5347552710628952993 6729392684902274934 12959603256112563573 447563419224619835 16215466003696787555 4768437790362016721 10753412206771789987 13375869077011934542 2982989178161009955 15955831012339863045 6430047368164628828 3093687946029099876 14265362923342489070 4859575245742280337 7172435919085215797 1858607116952341026 6296589146083330308 16577034042364514276 4289595040435271598 1749616895954370277 3333783507685655202 17246559193506056512 2143148094741611400 4090521049435579761 6815937795122574142 7601660655224760969 6903491644205633790 17546006739136404195 10302530859509299580 14271161576665278948 15409109049220865535 4753873983243312585 8139501125405103722 5938102206957645753 2897982330635352737 7273541998094734782 6645438536381043290 7163058882047798931 15807834989481223503 7394617918349647178 13123440190418469043 13106419335952525502 9506840497749578717 9145460847488939271 5369350192508372732 11941058032282141729 13453782036709204542 7220172131897439046 13880001443318003951 1133024055779044152 11042489824590250991 10974283140856641277 11132576697516210765 688698226035009847 9595703096429720613 6789629055722655271 15086771423952872380 9363890010644962920 3591062377207670884 7277729131948462324 8785181243244528742 10146731571948241174 17315740910115365637 564479808861689848 7540897614335258001 3071623777789769244 3087993552855164072 10049268630166218273 16437112542421425410 16620263799957285803 11982799681387590970 2473054700775607128 6887083570346034187 11193552882479727008 543666462931828114 5919012472263492333 3035961911712244109 9009367107914623566 12502660569429335069 15627154978350735028 5572871511375159042 2661180526994794134 5879305541327746802 2297966717711342950 11276078094156653158 6284527872296090465 1474032797063231091 15322319881971920961 18047403394020729711 9323660512571677002 527956602665491606 1885187947780292156 9304539224244642852 6893993509336130643 10388989542116734890 18283468312715565657 2579411387588797930 16897740374006858206 11849938830620058496 8637069004102352307 1154106882818735420 8576540331479588621 4328345307814134860 13562625932485152981 2412901508192024646 4004199255557915573 13694893892178354550 9744089803024382730 15147689370969657846 1241391706074087917 16909938813313414171 4734487875548634811 6806624347544492302 8760928469147933926 12630257314990659183 12298915638386275875 970974566941034931 4162847717716820161 12133785293820628847 5837996725476439972 12485759885819702189 7895326564884005403 18255670650362539784 9515372648484143036 5302872439964865222 17913714660773892052 11763361878183779557 17923678605029581110 16309523245245267182 15596125849859650078 12819545712125807716 10939764831059149028 5185513890602216057 15463607711326207660 709613225530494366 17582863950221029297 3415973691311280268 10862875871751874088 16995914294814450794 14576558781429432982 17886615381493522946 12862580342771681030 7954211329633253577 5917670920034423117 13809303768668150345 10069832770988056184 7306957801955397230 11185510314277029891 14279627003743084769 3104911128363483424 13029150542459402887 15094748496245610606 11524907263817062023 5648475493889317554 7920434679576246066 18104354050431764231 5381067779541152968 12988585142019390683 14576887341015682591 7324110740165503696 1784427480057399924 12552061518808763142 11176488407298009910 6207231811162178430 17419502844063945799 4419227473339705254 159922261938602532 13267089001744064357 9045430098690530456 16197601026800565543 9166028276710584201 10739669285863885379 13124994181231318555 15314819832197236826 1133161606409259071 6306199962936954657 12544298369871166577 9701880342800313689 11673002307608977016 7091751390854745818 10063200128364747033 3853450783187598815 18044284785239417829 17828191285813422109 8151599095666060963 1002487037776032703 18170394528413563568 12818498568124346002 1354214048384295150 8966354350209458439 11498991298899025410 8596503255432830035 1692211601446987042 7021654075482892137 17400560787036927897 9447515379729036214 3813821363066298500 12379484333951637810 4263152862273930040 4624405467425498774 6968210333569523361 736886286254451908 12323897913627482761 11430829737737455482 13649154092185930494 2060744743481426736 8065716801078677635 4470660260502529201 3709170685853163326 16057457893528505665 6169491954336736855 17566733698210840362 9045367693591104351 2091176015445186142 14750699657931762325 16498816209293411711 455600494087335544 10810985592520203348 12434031099950502960 12493124289552796908 17552427933318400438 4307126380023842185 6759260184334799497 14907856463443379384 15130454895216561389 4854549206875287287 8017865729115507981 6335312037528304181 5924433562412046038 321582927881292762 14756520008253329043 2916453467733530834 13310962465873616376 14630561332016243480 9013400377695528829 11960402663974387360 2882906131925487284 1397929207563806327 16840234660374065195 5993986528829693027 4096495722730062971 2683104969348491787 2386975586485787527 5994243658664028856 8531241962490820955 3343920689627001115 390761325616590277 2069860741003460493 14242685025442051210 8951350483647365309 1019600755034480329 377955535267664154 17115128841610220671 8449618916264254480 18275266624265576003 7594917580399106408 1383246030252984637 9780991321207800165 11837703246868196270 3424541656786022978 16348661525304905066 6674237133209542820 9845363674156118032 852367539878121157 667846738773143401 13069365762727620482 7286797864896099796 10933396122839775523 10817699218873087768 14932585558396662742 4383452945237109009 11406953207143330655 14143428819647515617 16294919374027086541 8104346660411672052 7104980831163142506 4322020782053220273 1067542658592354026 455250287253269732 17471738340441805859 9339362618387628283 7772195125601362135 16352052719249918453 7490451233239368180 11448784914196754975 14650646463929025264 8869389435894713459 529258570993679344 1510557063021849651 17784319741995809766 6965917036817877221 1368816249300838462 15132526398542481892 15882553807188571765 2382360525147431035 12205636639263419829 10400074455811101843 13069556065782753848 17149445661440948052 2540936880604519210 13673137711395175064 8462248526498106875 14840579016216610669 6519967052918535529 280
next_genome_id: 10000
next_species_id: 16
threshold: 6
innovations:
  next_node: 15
  next_innovation: 26
  connections: [[0, 5, 0], [0, 6, 5], [0, 9, 14], [1, 5, 1], [1, 6, 6], [1, 7, 10], [1, 8, 12], [2, 5, 2], [2, 6, 7], [2, 10, 16], [3, 5, 3], [3, 6, 8], [3, 11, 18], [3, 13, 22], [4, 5, 4], [4, 6, 9], [4, 12, 20], [4, 14, 24], [7, 6, 11], [8, 5, 13], [9, 5, 15], [10, 6, 17], [11, 6, 19], [12, 5, 21], [13, 5, 23], [14, 6, 25]]
  splits: [[0, 5, 9], [1, 5, 8], [1, 6, 7], [2, 6, 10], [3, 5, 13], [3, 6, 11], [4, 5, 12], [4, 6, 14]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8906407899694602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7369721735931344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8306083293529871, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36218830538548774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8651578076808247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.267907868973616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32767039196397374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7147931081572365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5904252182704725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1152977035993947, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4653497785028504, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9014607502987178, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8842588899250835, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6358330920711828, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9549807554049984, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5041247072078625, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32767039196397374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8654531811031876, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1331297436908277, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: -0.005589106072657918, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3202955109083172, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9095824166858129, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6195738511483706, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7791329683955002, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.583644098496332, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2952958310455416, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32767039196397374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9248051951934516, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7955919198775745, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.252013078577752, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.17131104753627613, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9014607502987178, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3873783216698758, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3310188787058077, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8507144587914548, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.0610651787056606, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.37287114522291026, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8155441623325426, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9429659311187732, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 0.7898958875098221, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.862131103329841, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5547894535638329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8306083293529871, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3371467109332031, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.357572980165905, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7864050121894235, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3548309114869101, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.429490921195299, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5904252182704725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0510557386703148, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5627797446878215, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3072177441125112, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3653643668866623, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.21526070668698283, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3237717883674647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.132918224027101, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2482682301326373, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2412578788305355, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.523358924287478, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.252013078577752, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.21069603479286353, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6829480241315216, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8306083293529871, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36218830538548774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6749008592362133, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.012523070199552, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.47976353058340643, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7147931081572365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7708626573190802, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 1.1152977035993947, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11076614332141937, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1793316305984543, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.05929972406689554, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36218830538548774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.627173938678887, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.895927573101862, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6212525311031124, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.579116557182531, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7708626573190802, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 1.5637825615038452, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5808690938888614, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8731887382002568, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24886630360527995, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0306360240641217, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8954605200718876, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5041247072078625, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.060206382124023, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6934201186794242, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2617534162455972, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0899006897573758, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5808690938888614, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.033169319119165, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24886630360527995, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6878233642445098, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4671661437013133, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.3947929990160444, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23143276677836622, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2682325508807244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.25316049915803807, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5201211545869102, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8801299257384958, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9095824166858129, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.039535468986909156, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9650073352721895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.27432129985127, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7273789658449665, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12047285867452363, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7597996377763623, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1331297436908277, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5814910084189182, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7142980224319881, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5261587129997687, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5880925437688851, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36218830538548774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8651578076808247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.267907868973616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.23637466003306584, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1033331958412178, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5904252182704725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1152977035993947, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.562349918321841, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9014607502987178, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5880925437688851, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8114577214403212, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7227120703795791, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.1850300106267633, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32767039196397374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5772042947766205, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5777759799114239, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 1.4647079045485278, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7142980224319881, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1321171494469895, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15768057101142724, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2462865584539022, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.583644098496332, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.9895913998929973, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2461290102037127, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.844345216091107, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.523358924287478, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4647079045485278, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5808690938888614, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.033169319119165, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.06553046911329005, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6878233642445098, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6013996373801318, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5041247072078625, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1071711106172906, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7276387673185006, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19672999294547244, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5713849860481475, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.676195356699957, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7095837855091546, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8842588899250835, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.390407823261678, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.27432129985127, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19784352200567112, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12047285867452363, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5589075136432244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9429659311187732, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 0.8545509796101243, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.12662489537556487, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.033169319119165, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.393455643942632, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0975126382513507, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8651578076808247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5041247072078625, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32767039196397374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7147931081572365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19672999294547244, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.23105224006373515, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.525238326078187, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3072177441125112, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15768057101142724, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3190881717957083, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9549807554049984, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5041247072078625, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.23637466003306584, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1033331958412178, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1331297436908277, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12531548173746598, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5808690938888614, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.033169319119165, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6757640453484182, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6878233642445098, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8287878336136771, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.042192206093431, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23143276677836622, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5771252619346696, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19672999294547244, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5201211545869102, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9285689485395392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8305733625191095, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8306083293529871, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.008291152094669574, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.03779075476307958, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.3318206040223144, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6469971293586986, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.33296608931085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5904252182704725, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 0.7898958875098221, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9285689485395392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8305733625191095, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9216453684303543, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1782980803318273, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8651578076808247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.3318206040223144, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5441874619104347, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5772042947766205, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5904252182704725, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 0.77230395380881, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3202955109083172, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5288698586858605, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.19638496141914083, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0062552402580214, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.228045354456985, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.267907868973616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32767039196397374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8745029176889161, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.566755904647266, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.252013078577752, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.30284737749091645, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5288698586858605, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24886630360527995, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6878233642445098, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.627173938678887, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.047514700951262, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.04421694461890402, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5771252619346696, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.08168025037324211, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 1.932169535363156, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6809713963590317, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7369721735931344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8306083293529871, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6358330920711828, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9549807554049984, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.267907868973616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32767039196397374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7147931081572365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5904252182704725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1152977035993947, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8467297794366344, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20636515337518924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8842588899250835, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.004051963731652786, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1384975498666219, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.267907868973616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32767039196397374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.4034691266867116, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.566755904647266, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 1.2571369535719719, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8467297794366344, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3072177441125112, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0885962969912097, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6248714454959184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8408850939465263, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.267907868973616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32767039196397374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5771252619346696, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2617534162455972, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0534614659777892, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.952596795680094, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3072177441125112, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1686643106870086, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.12546120605112776, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6013996373801318, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5041247072078625, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23143276677836622, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5771252619346696, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.41328979253158893, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5201211545869102, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6810410273333685, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5288698586858605, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7589651778907933, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11830783238630715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6013996373801318, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5041247072078625, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23143276677836622, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2412578788305355, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8776455563376233, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 1.380985701116456, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.676195356699957, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9014607502987178, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8842588899250835, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.241386200575639, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8507144587914548, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.9529291391299415, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.472126629878285, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5772042947766205, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.954360434024003, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 0.7898958875098221, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6828894334526396, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5261587129997687, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5880925437688851, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3121325816226309, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3195618926653996, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.65136105142457, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12047285867452363, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9248051951934516, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1244457179910143, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5931258089573221, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6742243254778314, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5288698586858605, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.17467513288275763, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.004051963731652786, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8408850939465263, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.267907868973616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32767039196397374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0353019381307327, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.566755904647266, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2571369535719719, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3202955109083172, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9095824166858129, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9116825170692497, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0387996361931604, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3000526580875873, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7273789658449665, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3993978720340271, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7553034607825103, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1331297436908277, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8358272558479403, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.21069603479286353, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5261587129997687, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3616828742879664, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36218830538548774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.357572980165905, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5015806132760976, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.47976353058340643, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9941830917001984, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0432371362946045, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 1.0510557386703148, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8801299257384958, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9095824166858129, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15768057101142724, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8114577214403212, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.27432129985127, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5864353411262466, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4818711341472138, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.816116394892712, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1331297436908277, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1152977035993947, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.06064396035320441, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8459186206281857, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5880925437688851, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.28668723624685954, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3237717883674647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4511632226471813, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23143276677836622, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2761012064524697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5777759799114239, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.252013078577752, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5808690938888614, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6926243189190795, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24886630360527995, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6878233642445098, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6013996373801318, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5041247072078625, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.767876201278961, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5771252619346696, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04036276618930287, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5201211545869102, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7142980224319881, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1321171494469895, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15768057101142724, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6442579078002513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4766161583852115, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5864353411262466, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32767039196397374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.844345216091107, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5777759799114239, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.22606095601014276, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1380010922906857, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9014607502987178, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8842588899250835, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8114577214403212, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8651578076808247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.2160718606166303, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.33772731255526817, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5772042947766205, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9429659311187732, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7898958875098221, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6192814066853913, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5288698586858605, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7589651778907933, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36218830538548774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6013996373801318, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4289180160081405, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23143276677836622, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2412578788305355, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7689969489212365, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 1.932169535363156, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5397655919339175, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5288698586858605, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24886630360527995, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.12175683614026947, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8408850939465263, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.590598353745998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32767039196397374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0353019381307327, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.346486615489602, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8073826661244502, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2572009811272935, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.577791558811447, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.19638496141914083, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2723385629807569, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6462625505829102, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.267907868973616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4162705137222096, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9248051951934516, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1331297436908277, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6878356779414667, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1720074307346502, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1909323591962893, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1686643106870086, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6442579078002513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6013996373801318, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5864353411262466, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.18981333963435632, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.844345216091107, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.26753116686867395, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5201211545869102, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7160650702090616, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9095824166858129, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8306083293529871, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4976426519864758, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.534633307762984, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7273789658449665, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32767039196397374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9248051951934516, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5904252182704725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.252013078577752, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7142980224319881, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3072177441125112, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5204937806611616, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6588042723437448, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.583644098496332, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5041247072078625, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.060206382124023, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.844345216091107, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5777759799114239, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1152977035993947, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7142980224319881, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3072177441125112, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9783228382094444, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7130907189718458, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.357572980165905, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.940547956565828, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3923768783161766, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2412578788305355, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.523358924287478, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0510557386703148, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5808690938888614, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1321171494469895, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9205180166789779, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6248714454959184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8954605200718876, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5041247072078625, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.060206382124023, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5771252619346696, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5777759799114239, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1152977035993947, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7142980224319881, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0894538235146185, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5111837234884125, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6248714454959184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8954605200718876, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5864353411262466, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5248408547599253, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9829263718146164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5777759799114239, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45231180213785405, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4820807706154187, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3072177441125112, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15768057101142724, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36218830538548774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9549807554049984, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.240197495970019, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.022767671025092084, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2412578788305355, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.055835353857365655, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12531548173746598, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3792179183858774, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3072177441125112, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.039535468986909156, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8114577214403212, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.27432129985127, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7273789658449665, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12047285867452363, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9407181669626818, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1331297436908277, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3710205863882585, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4258289885472156, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5547894535638329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3434961567708347, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9759478005957412, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8651578076808247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.267907868973616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23143276677836622, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5771252619346696, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.08159425346908011, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5201211545869102, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3202955109083172, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9095824166858129, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.432999672754511, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7791329683955002, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.247463600919871, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7898673975473276, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12047285867452363, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9248051951934516, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5787703463224052, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.252013078577752, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5808690938888614, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9982302629965003, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3653643668866623, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8114577214403212, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8651578076808247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5041247072078625, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32767039196397374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5771252619346696, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4856348665659084, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5773296343693002, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.01777166329076696, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.413869920457827, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15768057101142724, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6358330920711828, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9549807554049984, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7273789658449665, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2857235210206509, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7485776742498476, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1331297436908277, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12531548173746598, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3373024615293563, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8305733625191095, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1311567061806573, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14803849442402472, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3826622503605899, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.3318206040223144, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5441874619104347, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5772042947766205, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5904252182704725, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 0.7898958875098221, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2841845298290666, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3249015082147695, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7589651778907933, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.612228558031154, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6855110319753349, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7227307235923386, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32767039196397374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1033331958412178, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1802741439956264, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 1.932169535363156, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16677671951958262, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7329067835921874, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1686643106870086, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6878233642445098, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6013996373801318, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.094287126449697, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23143276677836622, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7722276987697492, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3873259575874917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6152491747381312, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3309761026020501, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5547894535638329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8306083293529871, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.008291152094669574, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.565597618538766, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.559719832966813, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.17951305713853705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9248051951934516, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5904252182704725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5108694792316446, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.21069603479286353, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.537106887659818, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7613830753205161, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36218830538548774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7053136862260097, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.2160718606166303, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4439452391778325, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5772042947766205, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7708626573190802, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 1.4647079045485278, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8801299257384958, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.1288611830857063, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.11073757848369159, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14803849442402472, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6462625505829102, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4972146062697007, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23143276677836622, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8191585078320804, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5777759799114239, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1085571537209675, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5808690938888614, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.029123850960418, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.36804136276717103, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6878233642445098, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6013996373801318, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.926178423822755, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23143276677836622, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.25755544023107646, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19672999294547244, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6512312149298608, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2634802712154674, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5547894535638329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3653643668866623, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8114577214403212, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.395809348988743, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.267907868973616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32767039196397374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5772042947766205, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.523358924287478, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4647079045485278, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9285689485395392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8305733625191095, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8842588899250835, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8114577214403212, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8651578076808247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.278436116418621, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5441874619104347, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5772042947766205, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5904252182704725, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 0.7898958875098221, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5595912795713052, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.452354508394299, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.432999672754511, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7791329683955002, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.228045354456985, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.388308693243367, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12047285867452363, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9248051951934516, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3633529430509258, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.252013078577752, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.67900853469984, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1793316305984543, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7613830753205161, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5173490730074289, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6940943354743818, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.895927573101862, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32767039196397374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5879698385112961, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7708626573190802, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 1.5637825615038452, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7142980224319881, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2893680674928572, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9783228382094444, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3121325816226309, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.357572980165905, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4071707172732992, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3923768783161766, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0965832333843575, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5777759799114239, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0510557386703148, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8467297794366344, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9014607502987178, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3653643668866623, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8114577214403212, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8408850939465263, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.267907868973616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32767039196397374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5772042947766205, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.523358924287478, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 1.2571369535719719, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5808690938888614, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.13029920607451, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24886630360527995, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6248714454959184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8954605200718876, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.9823094176754346, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.060206382124023, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5771252619346696, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2617534162455972, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0899006897573758, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16677671951958262, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3072177441125112, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14943818693356453, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6878233642445098, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.293951370240072, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5041247072078625, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23143276677836622, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5771252619346696, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6426525459050878, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5201211545869102, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8906407899694602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7369721735931344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8306083293529871, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36218830538548774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7700598801994925, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.267907868973616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32767039196397374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7147931081572365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5904252182704725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1152977035993947, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3329252761482087, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7369721735931344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8306083293529871, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36218830538548774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.627173938678887, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.267907868973616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32767039196397374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7147931081572365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7708626573190802, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 1.5637825615038452, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.06064396035320441, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7044318619491559, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5880925437688851, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14803849442402472, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3237717883674647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4511632226471813, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23143276677836622, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2761012064524697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1494612222784224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.252013078577752, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7142980224319881, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9291756382529697, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.39222105835512244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36218830538548774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.43306959929285216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.047612267422941, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.666080649992363, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7147931081572365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1257326598438986, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1152977035993947, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5808690938888614, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3072177441125112, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24886630360527995, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3121325816226309, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.01660444664869698, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.044807483183213, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.006211860482026987, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5771252619346696, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3665737035806198, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0899006897573758, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8906407899694602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5288698586858605, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8306083293529871, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36218830538548774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8408850939465263, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.267907868973616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32767039196397374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7676812755920135, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.566755904647266, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.348858925274102, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8906407899694602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9095824166858129, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2651287900402499, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5657279851942623, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8651578076808247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7273789658449665, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.15345804785755235, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9248051951934516, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1331297436908277, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.276123611224186, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.21069603479286353, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3072177441125112, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7613830753205161, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6248714454959184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.627173938678887, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5041247072078625, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.06568324409863036, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9941830917001984, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2617534162455972, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 1.5637825615038452, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2120655721478424, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3072177441125112, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7749050878201222, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2846392725509961, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.627173938678887, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5041247072078625, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8345876706973324, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7485776742498476, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1331297436908277, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 1.932169535363156, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7142980224319881, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5261587129997687, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4616635066846682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5163268393336699, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.43306959929285216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7227307235923386, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.23637466003306584, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1578144695605911, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8172495456830848, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1955437538446259, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3531385770674215, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.361100541638335, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7472220849453173, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.943394736001223, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.627173938678887, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5041247072078625, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12047285867452363, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.765560292746358, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1802741439956264, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 0.5328810114300686, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7142980224319881, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5261587129997687, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3653643668866623, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8114577214403212, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7124960639061757, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7227307235923386, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32767039196397374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9452780394779776, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8370798727260966, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8870762477636287, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8801299257384958, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9095824166858129, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.039535468986909156, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8114577214403212, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7644456513559723, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.4463125713106173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12047285867452363, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9248051951934516, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.15701669561579928, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3710205863882585, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3202955109083172, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1587773760690996, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0388822176665435, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6878233642445098, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.228045354456985, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7273789658449665, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.533769135294267, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9248051951934516, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.38958505754936773, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7329700257460586, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2411356908855236, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5261587129997687, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8923344209701458, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3121325816226309, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.357572980165905, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7273789658449665, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.35822237901058535, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9248051951934516, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5193165992348016, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.252013078577752, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.06270537562839162, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9095824166858129, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24886630360527995, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.03739759896044581, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8954605200718876, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5041247072078625, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.060206382124023, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5771252619346696, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2617534162455972, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8116068491629735, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7142980224319881, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3072177441125112, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.98537962595032, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6878233642445098, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.357572980165905, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.602956845742546, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23143276677836622, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5771252619346696, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.46350468364852937, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5201211545869102, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.08034545887821809, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.1288611830857063, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15768057101142724, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6358330920711828, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.02778134442335034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5041247072078625, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.57072306245035, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7485776742498476, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5777759799114239, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.252013078577752, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8801299257384958, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9014607502987178, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8842588899250835, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8114577214403212, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6462625505829102, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5992328913260114, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23852597252155805, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7262141553549205, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9429659311187732, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3635429798380918, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8801299257384958, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3072177441125112, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15768057101142724, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3221111730669561, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9549807554049984, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5041247072078625, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23852597252155805, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9248051951934516, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1331297436908277, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12531548173746598, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.30284737749091645, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.030957093922816, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7021263934266488, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6570081595644867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.627173938678887, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.1807124657886976, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32767039196397374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.57214413117938, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1802741439956264, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 0.7898958875098221, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.21452412103117124, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9014607502987178, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7589651778907933, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9836254855398247, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3943271931406405, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5041247072078625, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32767039196397374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.765560292746358, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.523358924287478, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.932169535363156, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5808690938888614, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3072177441125112, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5680991280682434, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6248714454959184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9959271376041893, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5041247072078625, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.763298758183376, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5771252619346696, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2617534162455972, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.6366703307843915, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5134745170878581, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9014607502987178, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4314078675302766, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8114577214403212, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8651578076808247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.3318206040223144, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5441874619104347, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5772042947766205, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5904252182704725, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 1.4647079045485278, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7142980224319881, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6198683536978642, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.282414174688896, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.004051963731652786, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8408850939465263, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5864353411262466, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32767039196397374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.844345216091107, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.337718558720963, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2571369535719719, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.10964624041964577, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.1288611830857063, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6735965048492784, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6358330920711828, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3237717883674647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4511632226471813, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32767039196397374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7485776742498476, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5777759799114239, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12531548173746598, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7142980224319881, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7061676385162325, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1463815113860063, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5126514847148226, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.43306959929285216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7227307235923386, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.23637466003306584, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5292850965864933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5777759799114239, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0510557386703148, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5087927986802265, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.976078462357213, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7589651778907933, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6570081595644867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.627173938678887, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5041247072078625, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7583570207126773, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.765560292746358, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1802741439956264, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 1.932169535363156, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16677671951958262, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.01287283081190016, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1686643106870086, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6878233642445098, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6013996373801318, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5041247072078625, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23143276677836622, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8393634477164555, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8393969979317764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5201211545869102, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3202955109083172, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9095824166858129, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5880925437688851, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3121325816226309, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.43306959929285216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7227307235923386, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12047285867452363, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5470368893122216, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1331297436908277, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.449901127236533, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8801299257384958, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3072177441125112, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.039535468986909156, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8114577214403212, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6013996373801318, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6545797055021241, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23143276677836622, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2412578788305355, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1331297436908277, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3710205863882585, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9285689485395392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8305733625191095, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8842588899250835, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8114577214403212, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8651578076808247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7273789658449665, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12047285867452363, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1711273958146124, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1331297436908277, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 1.0074605339929208, enabled: true}
species:
  - id: 0
    best_fitness: 3.508175573600449
    last_improved: 62
    created: 0
    members: [9900, 9901, 9902, 9903, 9904, 9905, 9906, 9907, 9908, 9909, 9910, 9911, 9912, 9913, 9914, 9915, 9916, 9917, 9918, 9919, 9920, 9921, 9922, 9923, 9924, 9925, 9926, 9927, 9928, 9929, 9930, 9931, 9932, 9933, 9934, 9935, 9936, 9937, 9938, 9939, 9940, 9941, 9942, 9943, 9944, 9945, 9946, 9947, 9948, 9949, 9950, 9951, 9952, 9953, 9954, 9955, 9956, 9957, 9958, 9959, 9960, 9961, 9962, 9963, 9964, 9965, 9966, 9967, 9968, 9969, 9970, 9971, 9972, 9973, 9974, 9975, 9976, 9977, 9978, 9979, 9980, 9981, 9982, 9983, 9984, 9985, 9986, 9987, 9988, 9989, 9990, 9991, 9992, 9993, 9994, 9995, 9996, 9997, 9998, 9999]
    representative:
      id: 9872
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.5402039951457409, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.269391062684536, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.3274535399487409, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.36218830538548774, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.8651578076808247, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -3.3169319940122524, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.3923768783161766, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.2412578788305355, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.5777759799114239, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.3320760108421343, enabled: true}
champion:
  fitness: 3.508175573600449
  generation: 62
  genome:
    id: 6274
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8906407899694602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7369721735931344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8306083293529871, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36218830538548774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8651578076808247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.267907868973616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32767039196397374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7147931081572365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5904252182704725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1152977035993947, enabled: true}
history:
  - [0, 3.0477401937058114e-67, 3.0477401937058116e-69, 3.03246320430217e-68, 0, 29, 1, 6, 10, 0]
  - [1, 9.082650195047267e-36, 9.082650195047267e-38, 9.037122839706007e-37, 0, 165, 1, 6, 10, 0]
  - [2, 9.082650195047267e-36, 9.082650195047267e-38, 9.037122839705978e-37, 0, 200, 1, 6, 10, 0]
  - [3, 9.082650195047267e-36, 9.082650195047267e-38, 9.037122839705978e-37, 0, 300, 1, 6, 10, 0]
  - [4, 9.082650195047267e-36, 9.082650195047267e-38, 9.037122839705978e-37, 0, 400, 1, 6, 10, 0]
  - [5, 9.082650195047267e-36, 9.082650195047267e-38, 9.037122839705978e-37, 0, 500, 1, 6, 10, 0]
  - [6, 9.082650195047267e-36, 9.092860563508368e-38, 9.037025931408065e-37, 0, 600, 1, 6, 10, 0]
  - [7, 9.082650195047267e-36, 9.082650195047267e-38, 9.037122839705978e-37, 0, 700, 1, 6, 10.01, 0.01]
  - [8, 5.531715509049604e-05, 5.531715516265813e-07, 5.503987437079679e-06, 0, 880, 1, 6, 10, 0]
  - [9, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 900, 1, 6, 10, 0]
  - [10, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 1000, 1, 6, 10, 0]
  - [11, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 1100, 1, 6, 10, 0]
  - [12, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 1200, 1, 6, 10, 0]
  - [13, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 1300, 1, 6, 10, 0]
  - [14, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 1400, 1, 6, 10, 0]
  - [15, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 1500, 1, 6, 10, 0]
  - [16, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 1600, 1, 6, 10, 0]
  - [17, 5.531715509049604e-05, 1.106343101809921e-06, 7.744401712669445e-06, 0, 1700, 1, 6, 10, 0]
  - [18, 5.531715509049604e-05, 1.106343101809921e-06, 7.744401712669445e-06, 0, 1800, 2, 6, 10, 0]
  - [19, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 1900, 1, 6, 10.01, 0.01]
  - [20, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 2000, 1, 6, 10.03, 0.05]
  - [21, 5.531715509049604e-05, 5.531715509049798e-07, 5.503987437152203e-06, 0, 2100, 1, 6, 9.91, 0.02]
  - [22, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 2200, 2, 6, 9.86, 0]
  - [23, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 2300, 1, 6, 9.68, 0.01]
  - [24, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 2400, 1, 6, 9.76, 0]
  - [25, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 2500, 1, 6, 9.67, 0]
  - [26, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 2600, 2, 6, 9.61, 0]
  - [27, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 2700, 3, 6, 9.81, 0]
  - [28, 5.531715509049604e-05, 5.531716794386829e-07, 5.503987424234218e-06, 0, 2800, 1, 6, 9.73, 0]
  - [29, 5.531715509049604e-05, 5.534865335857162e-07, 5.503956672395593e-06, 0, 2900, 1, 6, 9.8, 0]
  - [30, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 3000, 2, 6, 9.67, 0]
  - [31, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 3100, 1, 6, 9.57, 0]
  - [32, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 3200, 1, 6, 9.57, 0]
  - [33, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 3300, 1, 6, 9.58, 0]
  - [34, 5.531715509049604e-05, 1.106343101809921e-06, 7.744401712669445e-06, 0, 3400, 2, 6, 9.69, 0]
  - [35, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 3500, 1, 6, 9.61, 0]
  - [36, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 3600, 2, 6, 9.45, 0]
  - [37, 5.531715509049604e-05, 5.531715509526135e-07, 5.5039874371474e-06, 0, 3700, 3, 6, 9.33, 0]
  - [38, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 3800, 2, 6, 9.35, 0]
  - [39, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 3900, 1, 6, 9.38, 0]
  - [40, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 4000, 1, 6, 9.38, 0]
  - [41, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 4100, 1, 6, 9.37, 0]
  - [42, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 4200, 2, 6, 9.36, 0]
  - [43, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 4300, 3, 6, 9.35, 0]
  - [44, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 4400, 1, 6, 9.44, 0]
  - [45, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 4500, 1, 6, 9.31, 0]
  - [46, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 4600, 1, 6, 9.4, 0]
  - [47, 5.531715509049604e-05, 5.531715509049649e-07, 5.503987437152206e-06, 0, 4700, 1, 6, 9.39, 0]
  - [48, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 4800, 1, 6, 9.52, 0.01]
  - [49, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 4900, 1, 6, 9.51, 0]
  - [50, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 5000, 1, 6, 9.52, 0]
  - [51, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 5100, 2, 6, 9.53, 0]
  - [52, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 5200, 1, 6, 9.44, 0]
  - [53, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 5300, 1, 6, 9.52, 0]
  - [54, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 5400, 1, 6, 9.45, 0]
  - [55, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 5500, 1, 6, 9.47, 0]
  - [56, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 5600, 2, 6, 9.49, 0]
  - [57, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 5700, 3, 6, 9.5, 0]
  - [58, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 5800, 4, 6, 9.37, 0]
  - [59, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 5900, 2, 6, 9.31, 0]
  - [60, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 6000, 3, 6, 9.49, 0]
  - [61, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 6100, 1, 6, 9.54, 0.01]
  - [62, 3.508175573600449, 0.03508230890755539, 0.34905900673723217, 0, 6274, 1, 6, 9.65, 0]
  - [63, 3.508175573600449, 0.03508175573600449, 0.3490590622896755, 0, 6300, 1, 6, 9.79, 0]
  - [64, 3.508175573600449, 0.03508175573600449, 0.3490590622896755, 0, 6400, 1, 6, 10, 0]
  - [65, 3.508175573600449, 0.03508175573600449, 0.3490590622896755, 0, 6500, 1, 6, 10, 0]
  - [66, 3.508175573600449, 0.03508175573600449, 0.3490590622896755, 0, 6600, 1, 6, 10, 0]
  - [67, 3.508175573600449, 0.03508175573600449, 0.3490590622896755, 0, 6700, 1, 6, 10, 0]
  - [68, 3.508175573600449, 0.03508175573600449, 0.3490590622896755, 0, 6800, 1, 6, 10, 0]
  - [69, 3.508175573600449, 0.07016351147200899, 0.4911445803040621, 0, 6900, 1, 6, 10, 0]
  - [70, 3.508175573600449, 0.06873170859694014, 0.4812284733260619, 0, 7000, 1, 6, 10, 0]
  - [71, 3.508175573600449, 0.03508175573600449, 0.3490590622896755, 0, 7100, 1, 6, 10, 0]
  - [72, 3.508175573600449, 0.03508175573604869, 0.34905906228967165, 0, 7200, 1, 6, 10, 0]
  - [73, 3.508175573600449, 0.03508175573600449, 0.3490590622896755, 0, 7300, 1, 6, 10, 0]
  - [74, 3.508175573600449, 0.03508175573600449, 0.3490590622896755, 0, 7400, 1, 6, 10, 0]
  - [75, 3.508175573600449, 0.03508175573600449, 0.3490590622896755, 0, 7500, 1, 6, 10, 0]
  - [76, 3.508175573600449, 0.035081756498190876, 0.3490590622130723, 0, 7600, 1, 6, 10, 0]
  - [77, 3.508175573600449, 0.03508175573600449, 0.3490590622896755, 0, 7700, 1, 6, 10.01, 0.01]
  - [78, 3.508175573600449, 0.03508175573600449, 0.3490590622896755, 0, 7800, 1, 6, 10, 0]
  - [79, 3.508175573600449, 0.03508175573600449, 0.3490590622896755, 0, 7900, 1, 6, 10.01, 0.01]
  - [80, 3.508175573600449, 0.03568738508250046, 0.3490502081199424, 0, 8000, 1, 6, 10, 0]
  - [81, 3.508175573600449, 0.03508175573600451, 0.3490590622896755, 0, 8100, 1, 6, 10, 0]
  - [82, 3.508175573600449, 0.03508175573600449, 0.3490590622896755, 0, 8200, 1, 6, 10, 0]
  - [83, 3.508175573600449, 0.03508175573613302, 0.3490590622896623, 0, 8300, 1, 6, 10, 0]
  - [84, 3.508175573600449, 0.03508175573600449, 0.3490590622896755, 0, 8400, 1, 6, 10, 0]
  - [85, 3.508175573600449, 0.03508175573600449, 0.3490590622896755, 0, 8500, 1, 6, 10, 0]
  - [86, 3.508175573600449, 0.03508175573600449, 0.3490590622896755, 0, 8600, 1, 6, 10, 0]
  - [87, 3.508175573600449, 0.03508175573634094, 0.3490590622896409, 0, 8700, 1, 6, 10, 0]
  - [88, 3.508175573600449, 0.035516915623453514, 0.34904218035852047, 0, 8800, 1, 6, 10.01, 0.01]
  - [89, 3.508175573600449, 0.035081765498354636, 0.34905906130853664, 0, 8900, 1, 6, 10.01, 0.01]
  - [90, 3.508175573600449, 0.03508175573604869, 0.34905906228967165, 0, 9000, 1, 6, 10.02, 0.05]
  - [91, 3.508175573600449, 0.03508682732654704, 0.34905855622277643, 0, 9100, 1, 6, 10.03, 0.07]
  - [92, 3.508175573600449, 0.03508175573600449, 0.3490590622896755, 0, 9200, 1, 6, 10.06, 0.1]
  - [93, 3.508175573600449, 0.03508175573600449, 0.3490590622896755, 0, 9300, 1, 6, 10.04, 0.15]
  - [94, 3.508175573600449, 0.03508175573600449, 0.3490590622896755, 0, 9400, 1, 6, 9.96, 0.05]
  - [95, 3.508175573600449, 0.03508175573600449, 0.3490590622896755, 0, 9500, 1, 6, 9.92, 0.04]
  - [96, 3.508175573600449, 0.03508175573600449, 0.3490590622896755, 0, 9600, 1, 6, 9.72, 0]
  - [97, 3.508175573600449, 0.03508175573600449, 0.3490590622896755, 0, 9700, 1, 6, 9.74, 0]
  - [98, 3.508175573600449, 0.03508426117637629, 0.3490588113702442, 0, 9800, 1, 6, 9.67, 0]
# checksum fnv1a64 4f1ec7dc713c3bc5
