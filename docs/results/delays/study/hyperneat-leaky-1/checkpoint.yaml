taugait_checkpoint: 1
generation: 54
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

rng: 3988194944542482333 10982516200883120541 14011754079284050295 4847986963711375250 1140981317899260818 9341914113397647991 12071172420331657870 18255274856699120462 16199491041159745134 2329302937321972649 684118721546274572 8314023946782859097 9278336290188366274 16262986041359006064 13506083049316016497 17015882507565280489 4929286030495582715 14671155330178070230 18103983019503926296 2014053821094440336 17114199661873937293 7344895537788726897 18091855643746771128 16215014285205370501 8340357699605418983 17819923178861126206 1147196386798352815 444026649886364009 16593780198415747265 12724978854964393447 4079224939371913166 12749499896364583186 9380149345106399672 16521785607420090991 9719452059011071907 1140647648542786042 16161024085148169847 11859591539934297253 1184631766312973974 7734109601260009867 163588453114624504 3476922502099273492 13999984072824977905 11256631950266924553 15673684674354688618 7272334711161460428 12318851613661296018 4649646997603110257 10434828183521156138 5684257373682977043 10325460604639139286 11537848511131374374 8683105468737895754 7162007336059039384 5405935516233657925 11710930918462864440 2992163110805259019 12805190386998066939 6006504711971945173 651524565480835521 15084432136861659619 9385888140400333242 18356351298266017468 17422303358658955419 467507397958451171 7950376100266632317 14772120024730374170 3368501795068194914 17066390738212567043 13199324542737538038 12524543934889821235 5407542292839060774 5521136041448964032 16199231180267843579 3733314358876690619 18256184903308380078 7371432505358074490 16875912909300245276 4863301622764239760 9454997289967940321 15557030641830971546 15284140845802146418 8638877288973465708 8634956665526421804 10989400209548137098 11673289819082323993 964976903888069181 15024809862442143642 4985427933412648392 536826219321939907 5409677360373224614 17021428494918305687 17555531773066093924 4067985417308418962 15520844871231667873 7616345083448387238 5244570095493246351 10998431340302296158 8038981189574558650 10221391595726895026 16208361820338896654 11775215225234183120 5971265072996191851 3189964529057027040 7459749141556987841 5797953833577452371 2784781719435871180 3188897106610847961 10385142206069663962 888331355045130351 17630735744873230551 5055746646625761157 13773991226029644976 15893380884341050979 2526884897943913736 3484490174083004497 13842478037441483816 11880158911462173930 15456442730491338749 10154454058320284274 5619154860497131912 12154276567601923057 4358660796024694762 14286199938471250177 2547720401412065027 3016352882833796418 8455208638481933938 6333788381870435537 3886993129836621190 10532505267515893592 12023347514588859602 74026431039845925 5590139712404175073 5110748783689677857 6317403164982005955 17129794756227129317 5520063266881774880 12217203080242700011 7063309149377063868 14924949831649549326 3969763349544221608 5347303525103960908 5055052799301988806 18060750573346922975 12260808968548891755 1445844751852943489 1020697617161215731 4709843255266570666 3569600937442937706 9126291823719342388 17833917560841915177 8383882854461615756 2102211766478520375 8447336381816762805 15531573652789183405 16585029161504943518 2726875187265653531 572516053247002923 16526144089124259393 1565499345838704852 140456459265295568 11858178396083653743 5077076245909414388 1894782451983933251 12383707237061080220 10387323310889233104 9754022198210969310 1703587386207203713 78741827686574743 1219285402825501560 10148979622793662274 8902883392998388591 2952923722633975850 12857585452666732294 7762899293370315833 16458933193586009884 8354725903686324285 18248418573534447006 1073053573259276059 4383394921742250544 12812970854703500649 4513571148475138711 14540984582201046393 15798415444940228145 14655770262651252127 9488271505028806968 3174768150530803648 14239616189893963020 2518275160820211722 3243370926726317876 11215009755358442108 9008887639641686887 6571412021929329204 7043818150934467485 1881086518452384537 5231295630623415293 5380290678526126414 16439566835214436433 13332929865288466342 7113192431120663247 2852391677602767646 14117925301444883474 12220631891727399397 7145613423839949559 11131131797526454471 973547962922370177 4403202989425383126 12720445602612525988 16183989356818870135 4515947166301857110 17438114993477149583 9122568016525219445 1215785844609190246 6792215452609813141 2969716893284333869 5970587641005290914 3602902900595171945 9401960012893944167 11754299998074197345 15960206338922099411 12029075026685246109 15820267764489912426 9602289750207310423 9608445489457362644 13476792320381154765 13320243638876580127 2468081701146237145 4885091272620246997 14410562958781560694 4673045905001764636 15746503656700845304 9946430203398386318 15074333150095564633 16962669422826462541 14736591759752606177 16827594272413711975 10053260757311076363 16161791812475486522 5834298129790434859 17407391441204519415 10569676448272394926 9631980654078508462 17362550904670236792 5663725234370831860 10285901349255940634 13874654131274707887 12013525714576807118 8225015776864353499 4619153540583191451 16202768410332154289 17508501239943062201 4209097851049419336 9672646415331889798 2573403853550080443 6897305991097960124 9826959183290771643 6881185782422366905 5899970505945788949 14337849266585994275 1390791407099852853 6496755142177560489 18081871271704387618 12310853043843487319 2657997885219823562 364897711790104222 13692314228895996379 17738428821216946575 15716522140977214813 14520186735392153534 14689307434088274000 7231823826340617197 10159065218208432762 18238068838762672470 3633086486838505500 4894202232461359471 2151527956165651744 6092912225200874684 17399083977735191454 9309516983841469459 17983359171291601276 5095349471179827321 13820819445393003510 10426099874435718552 15756941494646091992 7849752883432434065 8596314535779302705 14527721592330539699 13499860718859091232 16205547648561434529 13421107525714059061 7290545564538422034 8347487536441540926 14933794879821640716 14277597274175048350 2233953929305691582 13829014823123156563 13686655749746364762 5271194004400717041 5546653158482322145 12999330569230050037 10330125589858352589 16973486948410465017 293190796150938073 17430094062138936529 1748381449939542558 198594529303985127 7009440676787199818 54584505917446757 5232926462430188776 17260511167414881413 15442497266474167967 3654139458567175097 227
next_genome_id: 5500
next_species_id: 8
threshold: 6
innovations:
  next_node: 9
  next_innovation: 14
  connections: [[0, 5, 0], [0, 6, 5], [0, 8, 12], [1, 5, 1], [1, 6, 6], [1, 7, 10], [2, 5, 2], [2, 6, 7], [3, 5, 3], [3, 6, 8], [4, 5, 4], [4, 6, 9], [7, 5, 11], [8, 6, 13]]
  splits: [[0, 6, 8], [1, 5, 7]]
genomes:
  - id: 5400
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8942705629811774, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4150408578928593, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3718803451667316, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.264261118541857, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0939655695221107, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09377438443023689, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.000318070222915, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7255090921147177, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.284982507680106, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.518377659640071, enabled: true}
  - id: 5401
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3495634304967008, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.07423115076206, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.997600076658077, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.861320889466821, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8166156897457012, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5757290891904874, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5796771499847702, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.14095092339816706, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14211075830013842, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.315277613874074, enabled: true}
  - id: 5402
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9324646572710189, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.4190329229924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2137172756609134, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18580547246557955, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.21610131732821736, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3128567278606959, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9432213162048246, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.20173865855096706, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1552321191817727, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.034335322276136, enabled: true}
  - id: 5403
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9324646572710189, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9040437280910414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0276955912449344, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.7780276476227423, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9482069054474181, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.012316262237460157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9305223868177266, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8036088784546842, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5845321416129656, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.9244789686841965, enabled: true}
  - id: 5404
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5498102030153942, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.474798069274457, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7526208260838134, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.5481312546193053, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0939655695221107, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7962531055076447, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0511214188839109, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.36227126157323036, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9474339212778493, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6946308504682284, enabled: true}
  - id: 5405
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7490933397930941, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.474798069274457, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2983783227171548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.327427833440221, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0939655695221107, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.23737710888034624, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4330706681699867, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.36227126157323036, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9474339212778493, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.202182868044405, enabled: true}
  - id: 5406
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0198908200834578, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.973992755170492, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7526208260838134, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.7780276476227423, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3932408146847237, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7962531055076447, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0511214188839109, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0630749488230138, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2766161601634574, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.4188496575554983, enabled: true}
  - id: 5407
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.807287167243644, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9850539048769598, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3718803451667316, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.9981765322837544, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9482069054474181, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6851286071613532, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.77820761567542, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6367643609993763, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5721264698007125, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.299997153132436, enabled: true}
  - id: 5408
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3495634304967008, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.07423115076206, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.15997236350680982, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.353427172871081, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.21610131732821736, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3128567278606959, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3003774696613508, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.16702527699931782, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6959816658467384, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.0735775697984513, enabled: true}
  - id: 5409
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9369851766607833, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9040437280910414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2137172756609134, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.8642474695029785, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.21610131732821736, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3128567278606959, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8007519659263482, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4606942831327, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0783971488640143, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.620167761287343, enabled: true}
  - id: 5410
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4558941447122337, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7415015622783003, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7782282195236203, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1576638116517597, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4775177692010697, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9133998645557322, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.563338596830439, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8021689041912207, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.404557630858407, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.175473856236576, enabled: true}
  - id: 5411
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.438307580620748, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7415015622783003, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.906528966427786, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.352953018602451, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9769291641886857, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5757290891904874, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.012018706767643, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.36227126157323036, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5465981685981347, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.5854826166291627, enabled: true}
  - id: 5412
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9324646572710189, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9040437280910414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3718803451667316, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.3085043439429795, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9482069054474181, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.34978502307882064, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.297173668477864, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6367643609993763, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5845321416129656, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.7066102237552836, enabled: true}
  - id: 5413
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
      - {innovation: 0, source: 0, target: 5, weight: 0.5463786194195959, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9040437280910414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3718803451667316, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6294215805185894, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9482069054474181, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5757290891904874, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.6040853860262136, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6367643609993763, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2263846117409236, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.034335322276136, enabled: true}
  - id: 5414
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7990408782042984, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.874944141134742, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6637030889582901, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.8258881838380105, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7721416065731017, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9982719438625733, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5796771499847702, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.14095092339816706, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4277825202898646, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.019450750442858, enabled: true}
  - id: 5415
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9369851766607833, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9850539048769598, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.04213828985225809, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.352799272821267, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.21610131732821736, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1910655588810921, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5271109643839412, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4606942831327, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.9624407797491545, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.034335322276136, enabled: true}
  - id: 5416
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1980063512689172, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.07423115076206, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.906528966427786, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7959922361661644, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7721416065731017, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.31586882380405384, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.012018706767643, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9507807675648792, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.298205486941199, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.761860970345999, enabled: true}
  - id: 5417
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9324646572710189, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9040437280910414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2137172756609134, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.309452012419224, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.396886138219524, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09377438443023689, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.297173668477864, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6367643609993763, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5845321416129656, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.034335322276136, enabled: true}
  - id: 5418
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.17828162773667766, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9040437280910414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0276955912449344, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.872655984259713, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9769291641886857, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9727927765513908, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0781074736942664, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.36227126157323036, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.964047212932952, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.203301280703183, enabled: true}
  - id: 5419
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7779397524033276, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.474798069274457, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7670634195523498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8421243813598096, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0939655695221107, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5757290891904874, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4644666791917458, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.36227126157323036, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9474339212778493, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6946308504682284, enabled: true}
  - id: 5420
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9324646572710189, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.05567788261205, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4302516793867555, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.9981765322837544, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9482069054474181, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5757290891904874, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.297173668477864, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4793559953127059, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5845321416129656, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.034335322276136, enabled: true}
  - id: 5421
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5498102030153942, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8538879767430954, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3718803451667316, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.7780276476227423, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0939655695221107, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7962531055076447, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.000318070222915, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7255090921147177, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.284982507680106, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.4188496575554983, enabled: true}
  - id: 5422
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2806439291382466, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.07423115076206, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5908011748847684, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.699734214211839, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8997264167824981, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03997692118710772, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7161737545069683, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3848549834978625, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.832221716306548, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.7066102237552836, enabled: true}
  - id: 5423
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9324646572710189, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.613571024062508, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2983783227171548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.327427833440221, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0939655695221107, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09377438443023689, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4644666791917458, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.14025964692779008, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9474339212778493, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6946308504682284, enabled: true}
  - id: 5424
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3351041457522865, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9040437280910414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0276955912449344, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.7780276476227423, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9769291641886857, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9727927765513908, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4644666791917458, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.36227126157323036, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4379212575671163, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.203301280703183, enabled: true}
  - id: 5425
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8942705629811774, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.033089022764814, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1502144464890365, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.264261118541857, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.130468164085226, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09377438443023689, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0581453387065634, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.36227126157323036, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5159363443581677, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6946308504682284, enabled: true}
  - id: 5426
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5498102030153942, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.23555563038673, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3271725346978443, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.7780276476227423, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3932408146847237, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5497255226440323, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0511214188839109, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0630749488230138, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2766161601634574, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.985390310063094, enabled: true}
  - id: 5427
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9324646572710189, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9040437280910414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6236258349236954, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.288688242539737, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6332173064904846, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7962531055076447, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9432213162048246, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8701613838531442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1552321191817727, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.034335322276136, enabled: true}
  - id: 5428
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9324646572710189, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9040437280910414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1492128715543732, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.411249112675776, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.21610131732821736, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3128567278606959, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8007519659263482, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4606942831327, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0783971488640143, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.034335322276136, enabled: true}
  - id: 5429
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.438307580620748, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5392697643877926, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.906528966427786, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.372263485687831, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9769291641886857, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5757290891904874, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.012018706767643, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.36227126157323036, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.964047212932952, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.761860970345999, enabled: true}
  - id: 5430
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7396201804855287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.268931322176278, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6236258349236954, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.7780276476227423, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6332173064904846, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3700875774678052, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.098199699358705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8701613838531442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8426716720802554, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1147620841706103, enabled: true}
  - id: 5431
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8942705629811774, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.495573825455739, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0276955912449344, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.264261118541857, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9769291641886857, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.012316262237460157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4195130140206115, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.21025838714218853, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.284982507680106, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.518377659640071, enabled: true}
  - id: 5432
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.1265948625464657, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.474798069274457, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0276955912449344, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8322543479945215, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9769291641886857, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.012316262237460157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8619331524932576, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.21025838714218853, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8426716720802554, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6946308504682284, enabled: true}
  - id: 5433
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1980063512689172, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7415015622783003, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8653050043044777, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7959922361661644, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9769291641886857, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5757290891904874, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.711885407254105, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7616100600123838, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.298205486941199, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.761860970345999, enabled: true}
  - id: 5434
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7640924045220254, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.7245624314425, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7782282195236203, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8545629429711563, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4775177692010697, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9133998645557322, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.563338596830439, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3848549834978625, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.4076281666955204, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.7066102237552836, enabled: true}
  - id: 5435
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5726566431529793, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3442581929729096, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0787672321013193, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7959922361661644, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9769291641886857, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5757290891904874, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.012018706767643, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7061320295001854, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.964047212932952, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.830226564667844, enabled: true}
  - id: 5436
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.19944798924359475, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.3929023415106725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7978413351088959, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.4210631382660828, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2200568922523285, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8701658698014354, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0511214188839109, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2830584486708785, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.115384832580597, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.890751664071958, enabled: true}
  - id: 5437
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1980063512689172, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.07423115076206, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6536516277224647, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4997215149785377, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0939655695221107, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6348070783804356, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3003774696613508, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.06910573492815411, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.298205486941199, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.561242759988018, enabled: true}
  - id: 5438
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.1265948625464657, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.268931322176278, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0276955912449344, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.56663233498723, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9769291641886857, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.34978502307882064, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1428913057617054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16069138040422593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.7358721432500617, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.5735648116077963, enabled: true}
  - id: 5439
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7490933397930941, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.474798069274457, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2983783227171548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.327427833440221, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0939655695221107, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.09332340234338149, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.750426389246666, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.36227126157323036, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.624175341152678, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6946308504682284, enabled: true}
  - id: 5440
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6880248695333719, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9040437280910414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2137172756609134, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.288688242539737, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3607548518541882, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7475233573021528, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.77820761567542, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6704517849354157, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.284982507680106, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.299997153132436, enabled: true}
  - id: 5441
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1980063512689172, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.7826549438149586, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5362050116252393, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.288688242539737, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3607548518541882, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03997692118710772, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8117552482238826, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4606942831327, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.298205486941199, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.2326324135908386, enabled: true}
  - id: 5442
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3560826273006676, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9040437280910414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7782282195236203, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2407642951207554, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2918036442176679, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9133998645557322, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.563338596830439, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.36227126157323036, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.404557630858407, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.7388046677163347, enabled: true}
  - id: 5443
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
      - {innovation: 0, source: 0, target: 5, weight: 0.9324646572710189, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9040437280910414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2137172756609134, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.537123490151325, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.21610131732821736, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3128567278606959, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8007519659263482, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4606942831327, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0783971488640143, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.034335322276136, enabled: true}
  - id: 5444
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9324646572710189, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.14019533471164, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2137172756609134, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.352799272821267, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.21610131732821736, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3700875774678052, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.443036820314322, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4606942831327, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0783971488640143, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9559963993178693, enabled: true}
  - id: 5445
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6811027329099523, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.5615417565670575, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.05995260480283374, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8008284000981258, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6631277165187939, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2670963724403514, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3003774696613508, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.262518807868654, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7045514992998103, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.0735775697984513, enabled: true}
  - id: 5446
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.05232975801552309, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.511593917785527, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5911528242367963, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9582625653950285, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2677173986521926, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09377438443023689, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5945189491722289, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0630749488230138, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2766161601634574, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.932625176713291, enabled: true}
  - id: 5447
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7490933397930941, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.07423115076206, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8926427845484775, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.327427833440221, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6631277165187939, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09377438443023689, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3003774696613508, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.16702527699931782, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9474339212778493, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7269769662784145, enabled: true}
  - id: 5448
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9369851766607833, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9850539048769598, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2137172756609134, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4018999517285873, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.13240396239662727, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7475233573021528, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8007519659263482, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4606942831327, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.284982507680106, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.310188402634316, enabled: true}
  - id: 5449
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5498102030153942, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.1862711980111085, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7526208260838134, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4107136605286574, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3932408146847237, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7962531055076447, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05910832104513575, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0630749488230138, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2766161601634574, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.4188496575554983, enabled: true}
  - id: 5450
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5028738242978342, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.474798069274457, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2983783227171548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.327427833440221, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0939655695221107, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5898337217949896, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9432213162048246, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8701613838531442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9474339212778493, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.447009426137635, enabled: true}
  - id: 5451
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6279946853689184, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7415015622783003, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4006365835322407, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.264261118541857, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9396205949686728, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8280537723952461, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.000318070222915, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7255090921147177, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.964047212932952, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.7683841570946073, enabled: true}
  - id: 5452
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.05232975801552309, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.325772894720361, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5911528242367963, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.8646855943382485, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9769291641886857, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6348070783804356, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9285830234376649, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.36227126157323036, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2766161601634574, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.7938266371653504, enabled: true}
  - id: 5453
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.27529036308480903, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.919023287603387, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7670634195523498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8407460218673206, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3139128950103134, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5757290891904874, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7636222264880648, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.101805311858131, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8928463868553465, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.109943254379082, enabled: true}
  - id: 5454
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
      - {innovation: 0, source: 0, target: 5, weight: 0.1980063512689172, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.07423115076206, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.878375007983671, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4997215149785377, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6332173064904846, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19823927212510806, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9432213162048246, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0441681259530533, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1552321191817727, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.5722344005254425, enabled: true}
  - id: 5455
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.438307580620748, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9229962677868, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.906528966427786, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1347996612761495, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9459445895730569, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5599221338380419, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.012018706767643, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.36227126157323036, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.964047212932952, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.761860970345999, enabled: true}
  - id: 5456
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.05180508899636904, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.952966191659122, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.056262087041282, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2322690063187536, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.25789819878338766, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3700875774678052, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7908403054647115, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8701613838531442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0783971488640143, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.467302752719859, enabled: true}
  - id: 5457
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.1265948625464657, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9850539048769598, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0276955912449344, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4018999517285873, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9482069054474181, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7475233573021528, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8619331524932576, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1451398886205295, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.284982507680106, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.5460931701291187, enabled: true}
  - id: 5458
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9324646572710189, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3711655240176808, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5400271863793262, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7959922361661644, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.955431125149129, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3128567278606959, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8007519659263482, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8701613838531442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0783971488640143, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.082230128461582, enabled: true}
  - id: 5459
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.025626358342781597, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.275597685395575, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3610518216155725, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7959922361661644, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.955431125149129, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9791903511625539, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7744741471220027, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8701613838531442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.8479458936859263, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.109943254379082, enabled: true}
  - id: 5460
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7640924045220254, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7415015622783003, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7670634195523498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8407460218673206, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4775177692010697, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5757290891904874, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7636222264880648, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7061320295001854, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8992553340284564, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.175473856236576, enabled: true}
  - id: 5461
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8942705629811774, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7970337312585465, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7670634195523498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8407460218673206, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5832776640199759, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5757290891904874, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8000440673648297, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5153318689478505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.284982507680106, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.7495155935623803, enabled: true}
  - id: 5462
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7779397524033276, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3442581929729096, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7670634195523498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8407460218673206, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8166156897457012, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.32544058246579444, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7636222264880648, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6500120542139999, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7644171263927424, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.7149161917066658, enabled: true}
  - id: 5463
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7779397524033276, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6370069299252283, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7670634195523498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.264261118541857, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0939655695221107, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5757290891904874, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.000318070222915, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.45698587852436845, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4768107308907985, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.109943254379082, enabled: true}
  - id: 5464
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9324646572710189, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5928428243745465, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2137172756609134, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.352799272821267, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0939655695221107, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.284560205127125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8007519659263482, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4606942831327, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0481038629533272, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.034335322276136, enabled: true}
  - id: 5465
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9324646572710189, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7312058882072217, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2137172756609134, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.352799272821267, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.21610131732821736, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.693260784084059, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8007519659263482, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4606942831327, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0783971488640143, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.034335322276136, enabled: true}
  - id: 5466
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3495634304967008, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9040437280910414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3718803451667316, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.9981765322837544, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8659844999061628, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9800352860942325, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.297173668477864, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.20696595791684036, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5845321416129656, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.034335322276136, enabled: true}
  - id: 5467
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1011635330444347, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8140144297250202, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6236258349236954, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7959922361661644, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.955431125149129, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9791903511625539, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.352374535279962, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8701613838531442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.247837948527265, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.290377511660436, enabled: true}
  - id: 5468
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5028738242978342, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.07423115076206, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6536516277224647, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4997215149785377, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8917954509381741, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9791903511625539, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4162713492707926, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8701613838531442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.298205486941199, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.109943254379082, enabled: true}
  - id: 5469
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.9689472168326776, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.268931322176278, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7782282195236203, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.7780276476227423, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4775177692010697, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9133998645557322, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4401213916095044, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.30864132181655585, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8426716720802554, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7289507816252789, enabled: true}
  - id: 5470
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8942705629811774, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4150408578928593, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3718803451667316, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.264261118541857, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0939655695221107, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09377438443023689, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.000318070222915, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.34128944581429904, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.284982507680106, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.8376693940619027, enabled: true}
  - id: 5471
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8942705629811774, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.07423115076206, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.666542636543011, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.353427172871081, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0939655695221107, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09377438443023689, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3003774696613508, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7255090921147177, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.47576831474922043, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.233277848037739, enabled: true}
  - id: 5472
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.05232975801552309, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9040437280910414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3122232483797978, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6984363407852414, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6683848436888898, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6348070783804356, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0511214188839109, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9788633737826377, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2766161601634574, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.7938266371653504, enabled: true}
  - id: 5473
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9324646572710189, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9040437280910414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2137172756609134, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.3082298031679365, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4775177692010697, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9133998645557322, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8007519659263482, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8887049572592514, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.404557630858407, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.175473856236576, enabled: true}
  - id: 5474
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.016263364999686, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5806682932070433, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7670634195523498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.3085043439429795, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8997264167824981, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.34978502307882064, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7161737545069683, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3848549834978625, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.832221716306548, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.7066102237552836, enabled: true}
  - id: 5475
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7396201804855287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9040437280910414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6236258349236954, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2322690063187536, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6207370393484686, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6348070783804356, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9432213162048246, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8701613838531442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2766161601634574, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.109943254379082, enabled: true}
  - id: 5476
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7490933397930941, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7415015622783003, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.535268497068146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.327427833440221, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.955431125149129, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09377438443023689, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4644666791917458, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.23921202400554034, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.8479458936859263, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6946308504682284, enabled: true}
  - id: 5477
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7396201804855287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.4190329229924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6236258349236954, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2322690063187536, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6332173064904846, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3700875774678052, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9432213162048246, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8701613838531442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.4455099063148884, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.109943254379082, enabled: true}
  - id: 5478
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6595554677906827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9040437280910414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2137172756609134, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.352799272821267, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6686757632811375, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.28704194913971237, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7636222264880648, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4606942831327, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.625601346099521, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.2680669557297937, enabled: true}
  - id: 5479
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9324646572710189, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9040437280910414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3718803451667316, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.8512883003689513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9482069054474181, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5757290891904874, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8324309757378126, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6367643609993763, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5845321416129656, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.034335322276136, enabled: true}
  - id: 5480
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1812571859606336, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9850539048769598, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5944476588226295, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4018999517285873, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.07483914831318339, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9133998645557322, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9818231098642272, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10130168202209411, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.94570806900552, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.295109584201838, enabled: true}
  - id: 5481
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7396201804855287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.759715778750937, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6236258349236954, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.356406718414377, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.42619108891445256, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.289548897363369, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0511214188839109, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0736069262793155, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1552321191817727, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.109943254379082, enabled: true}
  - id: 5482
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.504754922957459, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9850539048769598, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6536516277224647, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.483731624431799, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9482069054474181, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09377438443023689, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.77820761567542, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17480577894648786, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.677020621535065, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.890751664071958, enabled: true}
  - id: 5483
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1177559096399456, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9040437280910414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2618111640365053, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.3749345024444137, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9769291641886857, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.012316262237460157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1015865038237336, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.21025838714218853, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.494893876315027, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.7938266371653504, enabled: true}
  - id: 5484
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1980063512689172, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.4190329229924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9783233584442581, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2322690063187536, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0939655695221107, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09377438443023689, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6854216796134538, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8701613838531442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1552321191817727, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.109943254379082, enabled: true}
  - id: 5485
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3351041457522865, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7415015622783003, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0276955912449344, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1576638116517597, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5773098925881688, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9727927765513908, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.563338596830439, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10130168202209411, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.404557630858407, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.482923416333844, enabled: true}
  - id: 5486
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.855145907433929, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.874944141134742, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3176463583724374, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.7780276476227423, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9769291641886857, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8344207882640673, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.000336502976857, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.21025838714218853, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.188633819005314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.761860970345999, enabled: true}
  - id: 5487
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5498102030153942, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7415015622783003, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7526208260838134, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1576638116517597, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.13297755816732604, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6599565242881533, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.563338596830439, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10130168202209411, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2766161601634574, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.4188496575554983, enabled: true}
  - id: 5488
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9324646572710189, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9040437280910414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3718803451667316, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.0183846441188935, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.603235083523682, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5757290891904874, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0511214188839109, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0630749488230138, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2766161601634574, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.034335322276136, enabled: true}
  - id: 5489
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9324646572710189, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9040437280910414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2137172756609134, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.0047559091132605, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5792630092359904, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7962531055076447, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.220997149354357, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.34829671939056306, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.284982507680106, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.034335322276136, enabled: true}
  - id: 5490
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.007905833370863924, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9850539048769598, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5944476588226295, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.327427833440221, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9482069054474181, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7475233573021528, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4644666791917458, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17480577894648786, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9474339212778493, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6946308504682284, enabled: true}
  - id: 5491
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8942705629811774, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4150408578928593, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7137295898070588, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.727303502374646, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0939655695221107, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.35266975732674244, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.571822353845435, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7255090921147177, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.298205486941199, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.890751664071958, enabled: true}
  - id: 5492
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2811621229604727, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7415015622783003, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.906528966427786, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7959922361661644, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9769291641886857, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5757290891904874, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3003774696613508, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5111599070245806, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0956521740175473, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.197244297104107, enabled: true}
  - id: 5493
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
      - {innovation: 0, source: 0, target: 5, weight: -2.4685029236472786, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9040437280910414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0276955912449344, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.165562583977206, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.16098664859709175, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3128567278606959, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.712665828019151, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4606942831327, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8426716720802554, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.034335322276136, enabled: true}
  - id: 5494
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1980063512689172, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.7245624314425, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6536516277224647, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.0232644365635544, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8997264167824981, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09377438443023689, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7161737545069683, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.06910573492815411, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.832221716306548, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.890751664071958, enabled: true}
  - id: 5495
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2428706932610463, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.357621228375557, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.297833996361061, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4285970376714283, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9482069054474181, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0585623333027772, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.77820761567542, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17480577894648786, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.8479458936859263, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.109943254379082, enabled: true}
  - id: 5496
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.438307580620748, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.7245624314425, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3718803451667316, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.5058970202431836, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8997264167824981, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.34978502307882064, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7161737545069683, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3848549834978625, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.832221716306548, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.7066102237552836, enabled: true}
  - id: 5497
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.05232975801552309, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7415015622783003, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7782282195236203, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1576638116517597, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7821691435179918, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9133998645557322, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0511214188839109, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10130168202209411, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.956258031714707, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.175473856236576, enabled: true}
  - id: 5498
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7779397524033276, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.07423115076206, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6536516277224647, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.46693958627672, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8166156897457012, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5757290891904874, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.330407811105757, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.34079832374286245, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4277825202898646, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.315277613874074, enabled: true}
  - id: 5499
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9324646572710189, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9040437280910414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9111530960952806, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1576638116517597, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3607548518541882, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6574332627633903, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.563338596830439, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4606942831327, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.284982507680106, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.034335322276136, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 11
    created: 0
    members: [5400, 5401, 5402, 5403, 5404, 5405, 5406, 5407, 5408, 5409, 5410, 5411, 5412, 5413, 5414, 5415, 5416, 5417, 5418, 5419, 5420, 5421, 5422, 5423, 5424, 5425, 5426, 5427, 5428, 5429, 5430, 5431, 5432, 5433, 5434, 5435, 5436, 5437, 5438, 5439, 5440, 5441, 5442, 5443, 5444, 5445, 5446, 5447, 5448, 5449, 5450, 5451, 5452, 5453, 5454, 5455, 5456, 5457, 5458, 5459, 5460, 5461, 5462, 5463, 5464, 5465, 5466, 5467, 5468, 5470, 5471, 5472, 5473, 5474, 5475, 5476, 5477, 5478, 5479, 5480, 5481, 5482, 5483, 5484, 5485, 5486, 5487, 5488, 5489, 5490, 5491, 5492, 5493, 5494, 5495, 5496, 5497, 5498, 5499]
    representative:
      id: 5365
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.7779397524033276, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.3442581929729096, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.450384080027201, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.28121535984055, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.8166156897457012, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.5757290891904874, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.7636222264880648, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.5804663695111612, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.8858076356864975, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -3.5198755409335987, enabled: true}
  - id: 7
    best_fitness: 0
    last_improved: 54
    created: 54
    members: [5469]
    representative:
      id: 5469
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.9689472168326776, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 5.268931322176278, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.7782282195236203, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.7780276476227423, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.4775177692010697, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.9133998645557322, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.4401213916095044, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.30864132181655585, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.8426716720802554, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.7289507816252789, enabled: true}
champion:
  fitness: 10
  generation: 11
  genome:
    id: 1194
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.272618746139762, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3239501955694993, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.31997583061440515, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.643920306929849, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3482289188000659, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3162728197342164, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5470208733131063, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2946430364335895, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1409079894280515, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0377125770136773, enabled: true}
history:
  - [0, 0.8098154000889461, 0.017726615518476648, 0.10425008527113482, 0, 95, 1, 6, 10, 0]
  - [1, 0.8098154000889461, 0.010188224224804487, 0.0824381389182075, 0, 100, 1, 6, 10, 0]
  - [2, 6.43877708454071, 0.08362853829971323, 0.647299379499291, 0, 203, 1, 6, 10, 0]
  - [3, 6.43877708454071, 0.07355800205866254, 0.6419642304682048, 0, 300, 1, 6, 10, 0]
  - [4, 6.43877708454071, 0.13295258913685137, 0.8284048327339386, 0, 400, 1, 6, 10, 0]
  - [5, 6.43877708454071, 0.13372399741027693, 0.7159871589444391, 0, 500, 1, 6, 10, 0]
  - [6, 6.43877708454071, 0.2022664314281517, 0.8300788218906355, 0, 600, 1, 6, 10, 0]
  - [7, 8.495421434158603, 0.4759325809145134, 1.4486717012527712, 0, 710, 1, 6, 10, 0]
  - [8, 8.495421434158603, 0.3681387401362182, 1.3080186824537723, 0, 800, 1, 6, 10, 0]
  - [9, 9.991177697215058, 0.480332140829087, 1.5334463588632812, 0, 930, 1, 6, 10, 0]
  - [10, 9.991177697215058, 0.43631695523013264, 1.5468306944673669, 0, 1000, 1, 6, 10, 0]
  - [11, 10, 0.5503663458997144, 1.6563505428451106, 0, 1194, 1, 6, 10, 0]
  - [12, 10, 0.31250733333392544, 1.3120900923696643, 0, 1200, 1, 6, 10, 0]
  - [13, 10, 0.3763969342540963, 1.361117613570659, 0, 1300, 1, 6, 10, 0]
  - [14, 10, 0.6049697725178848, 1.871668832915743, 0, 1400, 1, 6, 10, 0]
  - [15, 10, 0.6608207032108068, 1.7358081975690982, 0, 1500, 1, 6, 10, 0]
  - [16, 10, 0.48728968943363526, 1.4374056617029736, 0, 1600, 1, 6, 10, 0]
  - [17, 10, 0.6491372063446152, 1.7727158685281417, 0, 1700, 1, 6, 10, 0]
  - [18, 10, 1.3279097482171611, 2.515104061796693, 0, 1800, 1, 6, 10, 0]
  - [19, 10, 0.946559645026272, 2.3069398264232337, 0, 1900, 1, 6, 10, 0]
  - [20, 10, 0.5142584320805675, 1.656061941451395, 0, 2000, 1, 6, 10, 0]
  - [21, 10, 0.8324491341267514, 1.8391184574205695, 0, 2100, 1, 6, 10, 0]
  - [22, 10, 0.897059078381385, 2.0610247892950833, 0, 2200, 1, 6, 10, 0]
  - [23, 10, 0.7149495212039753, 1.9889726090374003, 0, 2300, 1, 6, 10, 0]
  - [24, 10, 0.8125332749134752, 2.024037829486461, 0, 2400, 1, 6, 10.01, 0.01]
  - [25, 10, 0.786649022348718, 1.8410199184630673, 0, 2500, 1, 6, 10, 0]
  - [26, 10, 0.6926191578262876, 1.9216574122227736, 0, 2600, 1, 6, 10, 0]
  - [27, 10, 0.6582821862931668, 1.6599757480855473, 0, 2700, 1, 6, 10, 0]
  - [28, 10, 0.4163784169266894, 1.2723626158540402, 0, 2800, 2, 6, 10, 0]
  - [29, 10, 0.43874633399116286, 1.2739216857644449, 0, 2900, 1, 6, 10, 0]
  - [30, 10, 0.8686813805856721, 2.036439650809855, 0, 3000, 2, 6, 10, 0]
  - [31, 10, 0.6392832524801296, 1.891024783727752, 0, 3100, 1, 6, 10, 0]
  - [32, 10, 0.6243199380466894, 1.634476003122176, 0, 3200, 1, 6, 10, 0]
  - [33, 10, 0.8391853007486816, 1.949926071547472, 0, 3300, 2, 6, 10, 0]
  - [34, 10, 1.4127001524295886, 2.8808843476896304, 0, 3400, 3, 6, 10, 0]
  - [35, 10, 1.0630864619054636, 2.4553422521034185, 0, 3500, 2, 6, 10, 0]
  - [36, 10, 0.8067432011418352, 2.2120902607514137, 0, 3600, 2, 6, 10, 0]
  - [37, 10, 0.4617789773665733, 1.5017970798679283, 0, 3700, 3, 6, 10, 0]
  - [38, 10, 3.3140832193811023, 3.7044978445490138, 0, 3800, 2, 6, 10, 0]
  - [39, 10, 1.9495892430205157, 3.0258149434103125, 0, 3900, 1, 6, 10, 0]
  - [40, 10, 2.364842339357745, 3.380108833827126, 0, 4000, 1, 6, 10, 0]
  - [41, 10, 1.816045324474791, 2.9012634307607152, 0, 4100, 1, 6, 10, 0]
  - [42, 10, 2.300495721196911, 3.21849530227157, 0, 4200, 1, 6, 10, 0]
  - [43, 10, 1.8450963290454476, 3.151416043058249, 0, 4300, 1, 6, 10, 0]
  - [44, 10, 2.8487762202603877, 3.8799386953301163, 0, 4400, 1, 6, 10, 0]
  - [45, 10, 2.8117236595042594, 3.7407224175492884, 0, 4500, 1, 6, 10, 0]
  - [46, 10, 2.171446814359892, 3.600442283956689, 0, 4600, 1, 6, 10, 0]
  - [47, 10, 2.0307761912603928, 3.4572775057335967, 0, 4700, 1, 6, 10, 0]
  - [48, 10, 2.73077641848546, 3.7034647917430097, 0, 4800, 1, 6, 10.01, 0.01]
  - [49, 10, 2.782888062025295, 3.704790816650227, 0, 4900, 1, 6, 10, 0]
  - [50, 10, 2.3896577600626183, 3.7052898945746677, 0, 5000, 1, 6, 10, 0]
  - [51, 10, 2.6668394401905773, 3.7824580086856896, 0, 5100, 1, 6, 10, 0]
  - [52, 10, 2.672601145582704, 4.020918853511282, 0, 5200, 1, 6, 10, 0]
  - [53, 10, 1.8766266815832109, 3.301547020169708, 0, 5300, 1, 6, 10, 0]
# checksum fnv1a64 be0225052c155ae3
