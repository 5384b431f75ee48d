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
  target_species: 5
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

rng: 4414980197862896748 13289781493790904103 4785051129776675091 4758733042755313056 8848125420472411153 6841064131555294914 11913255532414215638 5849675337953542470 12514923691677615280 5449086319305985399 17876360699721888957 10773046139671963979 6298303346402829182 17396744427245412380 9357864735545968905 12541713474411778923 1505226078635965962 13830487252270934817 15700624325526629568 17396932935446135176 2289167491434005159 13810476817686064893 4031440602637878537 3343954643595787004 16980262277629351951 7988067818132517803 15212610228640275542 9262699633263550777 14401421581727119123 6019706961194271994 14825189898049543560 13170839454475989105 4691354320907621646 6862795041935532143 13931457729502182376 15403746927200052571 2837292969876098411 7384334184248374139 10864498401885958290 14104053719506019838 5232232510551207895 9776357009038808913 4440221870263925582 10881834584692092365 5090150556132125284 2778337696466794315 15909851430845548103 8606638370748280800 11435821234059933880 15428326957625555037 461323442528285478 13303605290882318225 10738113655663009245 13579365296757568919 10358185519373526524 12533447795457457376 4192598767947188041 14977311124326422663 16861419128614291266 9258623288343855335 17348056054377926037 7630486644220100033 747913016082109264 9730857493762474812 3983995907987663488 1215569852611593480 4949979342830015911 3847654203060514520 16131015353908571094 17037005528963615978 10588985704339586201 15301525538083679207 12068135476119449209 3750226829837503267 8834124507111773689 6695119105160170943 505259319263107203 10267567032988660211 1532514415825037385 11108865807019723530 15392690775233378625 4042528354910038888 13189906240808076611 773096430976442538 810322819059363636 163500752203728397 5928474199730731109 9875764410439922365 7841623009791939328 6359236122508144193 15264597503069170774 7512396437414812254 34171410540578335 3827852428601991508 14386721567010725527 15382038709203030020 14064052682878649357 956146819009084940 11254365704903681271 13714892658838345113 8546255016097063949 14815894195710738630 18229528970799596442 5945007091509637859 8975015338385009924 14232342934292450209 3265536736323033561 8044450738692681003 11414164873312995182 15649176281533341188 1561516693926071405 10092489691249808271 3428308627117007912 1728595143902189150 12674242333357511273 18178066859857234292 14595611964922648607 4871224751465945666 11073916707224901461 13402246062460573188 14949590731981681101 2701908119632888941 16451452080191267831 16562429215428753986 4892950925405517334 11713190868134416697 948137441652560172 10261298446260729519 12776146018511035682 1828067475399824908 8098515092471360936 8465501408157426595 6307320057775964321 3159961283845521107 7530947299438041275 7845244527777706441 13246378204330155207 15035457506794611520 13298263406996537872 9368076353634960690 17825984677024609467 12244158026315365252 14729781063401773289 3184185102141210307 11958675249659942317 240853934575180483 16524957863933908503 6515541633565284124 13392406623743588937 18341568737685212502 3066986123166559850 7214588061543887494 1959197983058489897 15226879196979837705 13742890364179290532 4661198223371746669 14120953861410175056 15473391431354581233 15320751013408045542 7995265663990170168 12294921487669087270 10190347273224109897 15071102762491528379 16371471738357118523 76054646777296318 8885508436107912663 9415463610477234768 1230640299719915404 7793994434070570557 8304113965297664352 5249795035351196744 10193822839878750297 10332017476548703953 11939990463590070431 7978436730744267800 15918760202556043251 7745005928966205989 6213345550229515297 4177694755724275634 9517217191098960312 3984490428503547319 17622435629090802072 17369186592827768646 15532573373680023961 5968753513898617433 5337623499699090694 2492736306550036023 1773171508810814085 6469976171171195776 18184178101140135323 6951813220199224736 10095493176600259729 13042561438175984198 5429991987133010125 9537312756598227558 9418480624467209464 10867528343563634008 11837422291421751387 3054854153252762744 6410501460634873222 11299291948191451051 3908507216940715950 13460389117502284856 6597637912333520489 14252648318391679082 8443217447919428224 323764050764681782 119427201366251293 4810049351644704292 11786248414365861076 3402106938788336392 5142053047287137109 243164282738795534 16898805810135240050 11840985494741685201 11714986417257090721 14555973404450434825 14238220439561082616 17399194149670191315 17040463113892474228 7974799136703390143 17697935803285103517 6943753470143400998 7798870221506337815 6101525264191661674 1136431886092041477 12168307039551027825 7306823344167566203 7740337849564741466 3809127923077823075 7058667506058495167 9437701253977387438 501320054416944840 10430020715937096766 15320600170830852272 2761568547050305807 14703758958777761328 18315935160878280380 1024639643571732236 9360638021406875836 15227047219341668679 14167125987313968143 16056600238886666396 9831208152392092345 1262219942198196384 16586868434112876521 1317628680264056240 17052487836835538845 17319437917373904324 3792465652321172699 4385152630864597446 9430081967308546431 6028908792343423889 4771432166660833277 6800134229051715779 3013788644734137938 5313776806400357967 10187384597388281489 17666360389621020431 9952338385808143381 9781820378415435248 814575870672820288 16942297446611503989 4015342709426359034 7907848045105491437 1740170855937134321 5978631800943714033 9705646505506316244 2680575780057845783 14202638302027858389 16901962711227144758 13301926296809752679 4228040926319666793 13843494604423037589 5021153388509872961 7810693251653854461 1372847716911927895 4159638570699596561 4475377086286525343 11157783145102075584 11260489224239405933 6152700770714944033 4423791386245793028 15964334158752578032 3308609813486393662 4982998890881275743 15973112983518596578 17839352081688667494 13830321924523098001 16485187238217458930 15582047471921168044 14828988859189045021 1753071847317368177 6501767751799885238 1663605206532262781 8502878526180739654 16798981039735557605 11933651130526777652 16461136389063810332 4699623018366310282 3053495548448977220 596144209143018425 6941923561028532742 11383448627780385253 18174311121466569606 15868793424415196778 4525977202306231019 2502638446385202776 3502285113244994582 727202424387761768 17088429554832872402 2794994100066125659 178
next_genome_id: 10100
next_species_id: 121
threshold: 7.2
innovations:
  next_node: 15
  next_innovation: 32
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 11, 24], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 9, 20], [1, 10, 22], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 14, 30], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 12, 26], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 13, 28], [9, 6, 21], [10, 7, 23], [11, 6, 25], [12, 7, 27], [13, 5, 29], [14, 6, 31]]
  splits: [[0, 6, 11], [1, 6, 9], [1, 7, 10], [2, 6, 14], [3, 7, 12], [4, 5, 13]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7955444899610546, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5357065877963382, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6666394387971859, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3198337503198776, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.34205423683370617, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5096315302378173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1347488788639341, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.0854967072964154, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.639831533790783, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4402704328478517, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.705181107377785, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.30248477892886827, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.0957664474214811, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.8016623728804806, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.19974940555432985, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.0340464898444911, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.22612386427637876, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3460148456241967, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.9919206148227957, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.937868369287886, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7955444899610546, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.935182209061707, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9614904323090958, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.44914693765856667, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.34205423683370617, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5096315302378173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1347488788639341, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.213710838563877, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.639831533790783, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.143700906871492, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.705181107377785, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7939309406940953, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.695825792397914, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.8016623728804806, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.646103912159798, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.0340464898444911, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.32927594998725657, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7825072571801921, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.61383536443804, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.937868369287886, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7955444899610546, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09146123046912424, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6666394387971859, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9612421673811007, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.34205423683370617, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5096315302378173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7982157796773925, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1668195820507354, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.639831533790783, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4402704328478517, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.705181107377785, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.30248477892886827, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.0957664474214811, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5026223068454834, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.43281931467477186, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.04330799451349018, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.02344475516695932, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3460148456241967, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.9919206148227957, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7692222707190626, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3463803231841593, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.935182209061707, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9614904323090958, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8995190864412136, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.34205423683370617, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5096315302378173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1347488788639341, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.04516826912171, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.634290004873847, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4402704328478517, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.169550004463335, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.38117653661651796, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.49756194556642613, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5026223068454834, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.646103912159798, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6902026317182579, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.038208807183336635, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.05209904876140459, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.842897026058366, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7692222707190626, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7955444899610546, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5357065877963382, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6666394387971859, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3198337503198776, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8433577047910982, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.32825304588257453, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1347488788639341, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.371936100672515, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.639831533790783, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4402704328478517, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3089485582769225, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8721508270954392, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.0957664474214811, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.8016623728804806, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.0024610963340880865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.300395177251017, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.42615312895332713, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3460148456241967, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.7713884297897953, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.937868369287886, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7955444899610546, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2413885339698487, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8065196406886985, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.44914693765856667, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.34205423683370617, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.32825304588257453, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7432837214233001, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.371936100672515, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.634290004873847, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45289567373021095, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.705181107377785, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.1012526161457476, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.0957664474214811, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8534543828194656, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.646103912159798, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.18977393156477168, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.13526701084075488, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.05209904876140459, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.0085401106775493, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7692222707190626, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7955444899610546, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3238314353705676, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6666394387971859, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3198337503198776, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.94075302439251, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.32825304588257453, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1347488788639341, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5774639911400524, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.281791507321372, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3555955126981572, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3089485582769225, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.1012526161457476, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.0957664474214811, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.376151135977923, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.0024610963340880865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4955932321017333, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.13526701084075488, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4274810722812983, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.7713884297897953, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.937868369287886, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7955444899610546, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3238314353705676, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6666394387971859, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3198337503198776, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.191109196053728, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0038287175512912, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1347488788639341, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.371936100672515, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.084086595343687, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.059979042467012855, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3089485582769225, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.1012526161457476, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.22227488693474606, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.719110716564151, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.0024610963340880865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7310684892318555, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.13526701084075488, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3460148456241967, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.7713884297897953, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.937868369287886, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7955444899610546, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.935182209061707, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3791304120296064, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.014295878051542865, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.34205423683370617, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.321460506930364, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3661573090064893, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1668195820507354, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.227759774282771, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.35422443462717623, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.705181107377785, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7939309406940953, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.0957664474214811, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5026223068454834, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.646103912159798, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1653246304805418, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.02344475516695932, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.05209904876140459, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.842897026058366, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5840693087730785, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7955444899610546, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3238314353705676, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6666394387971859, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3198337503198776, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.34205423683370617, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10205340040875993, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1347488788639341, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.20917087375018406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.639831533790783, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.059979042467012855, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3089485582769225, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.10109071832594077, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.09592552282403234, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.310183563734303, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6665515167646887, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.300395177251017, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.13526701084075488, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3460148456241967, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.7713884297897953, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9042351198507835, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7955444899610546, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5357065877963382, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8288099369206674, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.22557426640415262, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.34205423683370617, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3664564916696491, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9968186419431972, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8998281132623289, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.081789731498205, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4402704328478517, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3492676592614223, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.49985052074555436, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.0957664474214811, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.296802842984928, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.05193154786409149, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7263339516924388, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.22612386427637876, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.14303965232784088, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.9919206148227957, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8176685031071347, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7955444899610546, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6790859123941471, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1734395775470507, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.44914693765856667, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007379346347216376, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5096315302378173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1347488788639341, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.371936100672515, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.639831533790783, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.059979042467012855, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8129963819637314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6391662225661336, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.0957664474214811, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.310183563734303, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.45373702242710623, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.18977393156477168, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.016661643123459663, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3460148456241967, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.7713884297897953, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7406066538618259, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7955444899610546, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.07467703192055761, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6666394387971859, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3198337503198776, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2552762109951807, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1101828627364503, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7574665732028174, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.055458982519746236, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.6684027073995233, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.059979042467012855, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.4033378561566807, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.38973769406521974, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.0957664474214811, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.7239000382783978, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.45373702242710623, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4427590165876345, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.13526701084075488, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3460148456241967, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.7713884297897953, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7692222707190626, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7955444899610546, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3238314353705676, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6666394387971859, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8594812215317598, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.34205423683370617, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.32825304588257453, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1347488788639341, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.371936100672515, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.989154100770875, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.0461212031170363, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3089485582769225, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.43406774213805244, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3060064574697705, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.310183563734303, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.0024610963340880865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3567043968381851, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.13526701084075488, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8367521996477303, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.7713884297897953, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5520055563975677, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7955444899610546, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.935182209061707, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3694389415300998, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7269799250374557, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.34205423683370617, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1306898788324553, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1347488788639341, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1668195820507354, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.634290004873847, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8794780310577334, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.705181107377785, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7939309406940953, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.0957664474214811, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.737994725829824, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.646103912159798, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.18977393156477168, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.02344475516695932, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.05209904876140459, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.842897026058366, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9289028411310928, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7955444899610546, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3238314353705676, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.49370719893414844, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16530313707823518, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.34205423683370617, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.32825304588257453, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1347488788639341, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4252981469378676, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.639831533790783, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7624581808632143, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3524498457745047, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7939309406940953, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.0957664474214811, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.9957207823159533, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.0024610963340880865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.300395177251017, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.13526701084075488, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3460148456241967, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.7713884297897953, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.937868369287886, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8138940429128964, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5357065877963382, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8401363136423431, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24949246188211358, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.34205423683370617, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5096315302378173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9610906754386961, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1668195820507354, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.880501701771167, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4402704328478517, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.705181107377785, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7939309406940953, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.0957664474214811, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5026223068454834, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.19974940555432985, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6848921894027065, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.02344475516695932, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.34792096152264884, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.9919206148227957, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.937868369287886, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0476017147614267, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5323510749455502, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.870054184236153, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10970167439630746, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.407727608096945, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5096315302378173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1347488788639341, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1668195820507354, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.634290004873847, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4402704328478517, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2477422733835426, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8766328435508615, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.0957664474214811, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5026223068454834, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.646103912159798, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.18977393156477168, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6963889032908421, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.05209904876140459, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.842897026058366, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7692222707190626, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4530457920083372, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.935182209061707, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6478030764402268, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3198337503198776, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6851300315194587, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5096315302378173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1347488788639341, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9096958409819802, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.639831533790783, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4402704328478517, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.705181107377785, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5792467935692339, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7346154696505857, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7047776856223458, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.19974940555432985, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.18977393156477168, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.22612386427637876, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6503651435698016, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.508842692914905, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.937868369287886, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7955444899610546, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.935182209061707, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6666394387971859, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.44914693765856667, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.34205423683370617, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5096315302378173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2178268533403982, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1668195820507354, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.8414199331617533, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1403073078487171, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3089485582769225, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3682161852572015, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05788540679363671, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.9849081748461574, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.0024610963340880865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.414426349975278, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2547928018942621, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3460148456241967, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.7713884297897953, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7692222707190626, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1687013532452333, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8996383108861729, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9614904323090958, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.44914693765856667, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6851300315194587, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5096315302378173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10080457916075852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1668195820507354, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.634290004873847, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4402704328478517, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.705181107377785, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9534302355418953, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.31778857015897755, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4718556323357035, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.646103912159798, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.18977393156477168, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.02344475516695932, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.05351892624133123, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.8666552013372146, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7692222707190626, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7955444899610546, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.607414552464378, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6666394387971859, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0667393532884715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1467692053599944, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.32825304588257453, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1347488788639341, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.371936100672515, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.639831533790783, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.059979042467012855, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3089485582769225, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.1012526161457476, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.0957664474214811, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.310183563734303, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.09284049803976326, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.300395177251017, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.13526701084075488, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6807820944806384, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.206989262434967, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.937868369287886, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.36662494748002616, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.935182209061707, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9614904323090958, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.44914693765856667, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.34205423683370617, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5096315302378173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.43238719965379563, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1668195820507354, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.634290004873847, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4402704328478517, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.705181107377785, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7939309406940953, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.08841192484985452, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4071239787572787, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7392205636552422, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1530493690301596, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.02344475516695932, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.05209904876140459, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.5273982605160366, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7816658096858595, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7955444899610546, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.935182209061707, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.170871874120092, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.44914693765856667, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6905230214545466, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5096315302378173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.044667359821607355, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1668195820507354, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.306618207710238, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13394988344059888, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.705181107377785, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7939309406940953, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4110776828461628, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5026223068454834, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5898662567881929, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3447578441765385, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.02344475516695932, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.05209904876140459, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.842897026058366, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7059265161922506, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7955444899610546, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.935182209061707, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5390852789523102, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.44914693765856667, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6851300315194587, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5096315302378173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.45479646553960773, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1668195820507354, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.634290004873847, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.483672657874099, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.705181107377785, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.640871772630939, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.0957664474214811, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.0243564317993252, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0554823110380878, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.18977393156477168, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.40980600698804553, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.13906067653125276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.288542878482623, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7692222707190626, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9841061951800927, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3687671507572194, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6666394387971859, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.415682179199067, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.02701915501897545, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.32825304588257453, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1347488788639341, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1668195820507354, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.634290004873847, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.059979042467012855, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.705181107377785, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.640871772630939, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5934089596009764, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.7239000382783978, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5823263740154014, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.300395177251017, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.15007115938589505, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.13906067653125276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.4176077363521653, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7692222707190626, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7955444899610546, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3238314353705676, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6666394387971859, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3198337503198776, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7752340362273429, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.32825304588257453, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1347488788639341, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.371936100672515, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.639831533790783, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.059979042467012855, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3089485582769225, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5587458933379226, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9162374228417339, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.310183563734303, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.21778585952757443, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.300395177251017, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.505484269654062, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3460148456241967, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.7713884297897953, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.937868369287886, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4345428358812595, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.935182209061707, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6666394387971859, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.44914693765856667, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6851300315194587, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3618891721485127, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5034566583540565, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7745640368028904, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.333607385545819, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6395820251628077, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3089485582769225, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.640871772630939, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.0957664474214811, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.310183563734303, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.0024610963340880865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.300395177251017, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.13526701084075488, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3460148456241967, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.842897026058366, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.937868369287886, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7955444899610546, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.935182209061707, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6666394387971859, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.26706545908168655, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8756067114225754, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5096315302378173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4984690546921047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1668195820507354, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.639831533790783, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4402704328478517, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.705181107377785, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7939309406940953, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5446287439474837, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.8016623728804806, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.19974940555432985, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5578418849724265, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.02344475516695932, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3314314303636645, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.9919206148227957, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.37224576900118567, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2996471825359126, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3351868128638653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7396653457105797, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9360613912158218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.026555049466872923, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.045399057741533855, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9833475114974564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0519366052017487, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19054885280740774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.541483647721511, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.437383225312556, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.10218680010098541, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05859469044033183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.21619457376712847, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6325892034848014, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.05634098264506404, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8429998991597005, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.26581080922547423, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0562646568724299, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.45387514638186754, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4249424514288075, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3351868128638653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7396653457105797, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9114053745407197, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1211740218879373, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2918061675572012, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9833475114974564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0519366052017487, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6629191013755908, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.541483647721511, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5749065204087893, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.10218680010098541, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05859469044033183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.21619457376712847, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7057945907187201, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.05634098264506404, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8429998991597005, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4110320111887001, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3779647785531237, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.14267778983680213, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2996471825359126, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3351868128638653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7396653457105797, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9010775028119902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.026555049466872923, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.045399057741533855, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.00724400821968, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5905118465308734, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1406099184698273, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2611130660226217, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.437383225312556, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09852895351871749, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1573208212368459, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.07377441471375362, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5027010566994465, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.78340438045425, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8429998991597005, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4946335444060879, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.248160171242858, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5752162902168738, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.03835513281817923, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3351868128638653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7396653457105797, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5359849985789262, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7761504858072928, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7802375972477695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5843367025299834, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.082753037818534, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19054885280740774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.541483647721511, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.437383225312556, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.6210927086043012, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05859469044033183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7568244429719438, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4878944718202724, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8250821514941862, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8429998991597005, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0084955795888903, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0562646568724299, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5657316283638164, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.036813938202663155, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3351868128638653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7396653457105797, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9360613912158218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1087744084522567, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.178465212387509, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9833475114974564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0519366052017487, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.02190175301534339, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.074927388476394, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.437383225312556, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.009077972369392201, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05859469044033183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.000943106712771119, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.13451880452423737, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.10234668511863959, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8429998991597005, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.26581080922547423, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0562646568724299, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.20426996522069, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2996471825359126, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3351868128638653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.015138247831291252, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9114053745407197, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1211740218879373, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.22414040470268712, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9833475114974564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2374519159204538, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1930896308301646, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.541483647721511, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.437383225312556, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9587221038970135, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05859469044033183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.21619457376712847, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7057945907187201, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.05634098264506404, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8429998991597005, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.25383886934571076, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6665373965784724, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7126105797950835, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2996471825359126, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3351868128638653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5853933354045417, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0979309971603, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.026555049466872923, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.178465212387509, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9375856858859186, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1474214900642905, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.24013733046193153, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.541483647721511, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.437383225312556, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.05625831581319307, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05859469044033183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6101058520387586, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4535343022718316, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.10234668511863959, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8429998991597005, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.42792191108359545, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3779647785531237, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.45387514638186754, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2996471825359126, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3351868128638653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5670178304054503, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9360613912158218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.026555049466872923, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.178465212387509, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.728532548085309, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6928488079630042, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6888149625633053, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.541483647721511, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.437383225312556, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.10218680010098541, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05859469044033183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.07375730649765935, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9527606214220168, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.05634098264506404, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3223293920969272, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.26581080922547423, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0849239085059816, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6985824299790854, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2996471825359126, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3270330653126596, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7652569550832329, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9360613912158218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3693968925766542, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21137465681745504, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9833475114974564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0519366052017487, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6847430891107291, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.541483647721511, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.437383225312556, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.10218680010098541, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.11456598263979889, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.21619457376712847, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7057945907187201, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9124905785295334, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0235549517538967, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0084955795888903, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0562646568724299, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.058162792755196646, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2996471825359126, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3351868128638653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7396653457105797, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9114053745407197, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.026555049466872923, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.045399057741533855, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9833475114974564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0519366052017487, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6629191013755908, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.541483647721511, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.437383225312556, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.10218680010098541, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.19257698292737144, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.21619457376712847, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3663543082357153, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4830283648470521, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0691709712870556, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.26581080922547423, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7969576729104295, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.14267778983680213, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2996471825359126, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3351868128638653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14416518393837174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9360613912158218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1211740218879373, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.03133095710771959, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9833475114974564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.520436399694164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6629191013755908, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2968142197932846, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.437383225312556, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.10218680010098541, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05859469044033183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.13810322002067865, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6325892034848014, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3664022787367725, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8429998991597005, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.47005955266670507, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3779647785531237, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.14267778983680213, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.03835513281817923, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1439641711758675, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7652569550832329, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.602803912836067, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.942242150969686, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.49589243292348173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9833475114974564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8659376423617986, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.232548109796612, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4681460828922215, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.46433909756973424, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6557787833214342, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05859469044033183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.026763821213618977, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4878944718202724, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.1457050064913146, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8429998991597005, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6175391970595467, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.873739152069585, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.45387514638186754, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.09994022847436951, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3351868128638653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7396653457105797, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9360613912158218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.026555049466872923, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.045399057741533855, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9833475114974564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0829545273477557, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1210069080658238, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6502123332810346, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.437383225312556, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2140142473579505, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05859469044033183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.21619457376712847, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6325892034848014, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1606030410385377, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8429998991597005, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2025788975497957, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3779647785531237, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.45387514638186754, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5194460019630944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3351868128638653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.12491842556258026, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16165921209613632, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.026555049466872923, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0015596602527763181, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.899145598232037, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6700408962743372, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19054885280740774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.541483647721511, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.437383225312556, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.10218680010098541, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05859469044033183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.21619457376712847, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6325892034848014, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2318983567941374, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8429998991597005, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.26581080922547423, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.2650767755689003, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8051087798208919, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.25206855660990024, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5716120664619215, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7396653457105797, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.029916480285164693, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5918688755812294, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5488682640056122, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9833475114974564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1555769414016726, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19054885280740774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.197995574925546, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.437383225312556, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.009077972369392201, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5103123619995886, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6101058520387586, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8508449806977273, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.05634098264506404, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2577815744774189, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.26581080922547423, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0562646568724299, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9103539317487307, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2996471825359126, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3351868128638653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7697804603895081, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9360613912158218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5665682863674082, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4188593454247598, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9833475114974564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0519366052017487, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5299177715601446, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.541483647721511, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7398925022469105, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.130389697292224, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5715475360485913, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.21619457376712847, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8508449806977273, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.10234668511863959, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0012541344069184, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9414221110236298, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0562646568724299, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.45387514638186754, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2996471825359126, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3351868128638653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7396653457105797, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5663729291130577, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.026555049466872923, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.23800656361714248, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.359094168746, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.698016455576219, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19054885280740774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.541483647721511, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.437383225312556, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0409508383174322, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05859469044033183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4370742719258325, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6325892034848014, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2318983567941374, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8429998991597005, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.26581080922547423, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0562646568724299, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6880381552828516, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2996471825359126, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3351868128638653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7396653457105797, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9360613912158218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2237044996249911, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7618264315356372, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9833475114974564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0519366052017487, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19054885280740774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1324482722360556, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.437383225312556, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.10218680010098541, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.06042954606411616, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.564892986874052, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.47536949322426014, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.05634098264506404, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8429998991597005, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.36443327189648606, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0562646568724299, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.33970932521985353, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2518461425330999, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1112459562196684, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7396653457105797, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9360613912158218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.026555049466872923, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8297140656430366, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9833475114974564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1601289069315257, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.33219180768869416, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4626015294581167, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7111227674087753, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09423350688878454, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2044249024958345, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9373099330132744, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.722103983220659, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.05634098264506404, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.307889003554494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.26581080922547423, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0562646568724299, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3543580419728981, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6197666993913505, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3270330653126596, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7396653457105797, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9360613912158218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.026555049466872923, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7802375972477695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5843367025299834, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6752671046712562, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6847430891107291, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5712112164731753, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.234388348039556, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.10218680010098541, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.17971430805404592, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.21619457376712847, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2767118583746223, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9124905785295334, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3750084439975201, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0084955795888903, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.08408846946436, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.45387514638186754, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.03835513281817923, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7188267831989356, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7652569550832329, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9360613912158218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7761504858072928, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7802375972477695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5843367025299834, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6081954919963752, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19054885280740774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7056699753676221, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.46433909756973424, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6557787833214342, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05859469044033183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.026763821213618977, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5190949416514393, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1048719876545001, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8429998991597005, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0084955795888903, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0562646568724299, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5311414201615174, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.47784644473088966, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.69848964763645, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7396653457105797, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9360613912158218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.026555049466872923, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0015596602527763181, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.94338159827805, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6700408962743372, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19054885280740774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.541483647721511, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.437383225312556, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.10218680010098541, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05859469044033183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3977064812854774, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.0515282247232598, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.05634098264506404, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8429998991597005, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.26581080922547423, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3779647785531237, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6340961451158305, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2996471825359126, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3351868128638653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.369603038631666, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14229194973232406, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.026555049466872923, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.045399057741533855, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.370096135347774, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6158656131880837, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19054885280740774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.541483647721511, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.437383225312556, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7937405668360193, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.19257698292737144, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6264574563086823, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6325892034848014, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9257430088162588, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.540362710202863, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6192457258736082, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.4318769676785967, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.45387514638186754, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.056225078983845156, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3351868128638653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4816022997118774, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9360613912158218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.31838672519180555, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8297140656430366, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9833475114974564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0858077453748671, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.33219180768869416, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.541483647721511, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7111227674087753, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.10218680010098541, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05859469044033183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.21619457376712847, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6325892034848014, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32242143116283084, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8429998991597005, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.26581080922547423, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7080184659570996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9516518331204205, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.25206855660990024, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3351868128638653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7396653457105797, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2767183220498683, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1211740218879373, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.178465212387509, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9833475114974564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0519366052017487, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19054885280740774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.541483647721511, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.437383225312556, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.10218680010098541, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05859469044033183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10623741078012883, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8508449806977273, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.42952871068013704, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.863910902893571, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.26581080922547423, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0562646568724299, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7613001159152744, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1878968899044864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3351868128638653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3474158950822649, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9360613912158218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.026555049466872923, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.178465212387509, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9833475114974564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0519366052017487, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.32889233110544913, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0586629239438425, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.437383225312556, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7423494565718229, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05859469044033183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6023047206278938, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6325892034848014, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1606030410385377, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8429998991597005, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2025788975497957, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3779647785531237, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3103101456233178, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.33750832032515476, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3351868128638653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7396653457105797, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9360613912158218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.026555049466872923, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8297140656430366, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9833475114974564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.136283986996963, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.42294812344234456, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4380922944023193, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8851032505701539, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.10218680010098541, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.45516107768777114, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.21619457376712847, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.722103983220659, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2318983567941374, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9025856808211898, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.26581080922547423, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0562646568724299, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.45387514638186754, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.231059107421207, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3351868128638653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7690127918338133, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9360613912158218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6799634960796034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8297140656430366, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9833475114974564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6700408962743372, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19054885280740774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.541483647721511, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.16426365924150232, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5730769918413672, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.45516107768777114, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5218075371064026, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.839747287335413, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4296141936395971, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8429998991597005, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.26581080922547423, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0562646568724299, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.006064372666878537, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2996471825359126, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3351868128638653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1045394359012029, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9360613912158218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.026555049466872923, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0015596602527763181, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.899145598232037, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0519366052017487, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4898664093130609, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.541483647721511, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.437383225312556, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.12468410596357146, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8546276810307464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.21619457376712847, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6638455745387932, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1606030410385377, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8429998991597005, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.26581080922547423, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3779647785531237, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.38004076369651574, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2996471825359126, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7622007016574631, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.625458224073985, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9360613912158218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.026555049466872923, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8297140656430366, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.899145598232037, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0519366052017487, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.08927886856111147, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.541483647721511, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7111227674087753, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.10218680010098541, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.45516107768777114, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.21619457376712847, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6325892034848014, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2318983567941374, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0649992064198788, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.26581080922547423, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0562646568724299, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.45387514638186754, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2996471825359126, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3351868128638653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7396653457105797, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9360613912158218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18558454068698732, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.178465212387509, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9833475114974564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0519366052017487, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19054885280740774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.197995574925546, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7111227674087753, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.10218680010098541, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0976643701567381, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.09517596091076247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8508449806977273, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.05634098264506404, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.863910902893571, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.26581080922547423, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.9662734205246313, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3543580419728981, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2996471825359126, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.04366465235678185, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4088795005074932, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9360613912158218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.026555049466872923, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8297140656430366, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7191185538801632, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7567501981331266, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.02190175301534339, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.541483647721511, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.437383225312556, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.23460916254105318, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.04180763807268395, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.21619457376712847, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6325892034848014, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1606030410385377, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.307889003554494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.26581080922547423, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3779647785531237, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3543580419728981, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2996471825359126, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3351868128638653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6267222624800273, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9114053745407197, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1211740218879373, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.045399057741533855, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9833475114974564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0519366052017487, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6629191013755908, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.541483647721511, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.437383225312556, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2598772620106513, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05859469044033183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.21619457376712847, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.26310134578156796, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.05634098264506404, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8429998991597005, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.16644540418855525, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9082594699979003, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.14267778983680213, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.34257403193306796, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3351868128638653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7396653457105797, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9360613912158218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.026555049466872923, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.045399057741533855, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5371159912045265, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4303619475677487, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.14658236002554675, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6508596606252648, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.437383225312556, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.10218680010098541, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.19257698292737144, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.21619457376712847, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6325892034848014, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.05634098264506404, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.540362710202863, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6192457258736082, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0562646568724299, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.45387514638186754, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.25210389194121097, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3270330653126596, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7396653457105797, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9360613912158218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.026555049466872923, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.820928580635518, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9833475114974564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.135999487331131, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24549981346458982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4966590763917524, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.46433909756973424, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2901349009366639, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05859469044033183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7568244429719438, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6325892034848014, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9124905785295334, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6007228017539423, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0084955795888903, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6894445340630142, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.058162792755196646, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2996471825359126, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.48848553834143527, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7396653457105797, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3045768445051278, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.026555049466872923, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5912418088904777, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.899145598232037, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6700408962743372, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19054885280740774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.541483647721511, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.06373218914596945, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.10218680010098541, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05859469044033183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.21619457376712847, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6325892034848014, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4913143460132543, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8429998991597005, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.26581080922547423, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0562646568724299, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.006559534109230436, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2996471825359126, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2233910507433609, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7396653457105797, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9360613912158218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.026555049466872923, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.178465212387509, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9833475114974564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0519366052017487, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.33219180768869416, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.541483647721511, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.437383225312556, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.10218680010098541, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.45516107768777114, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.21619457376712847, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.722103983220659, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3001519235288587, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8429998991597005, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.0655200168834092, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.572745282482216, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.46965347865832785, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2996471825359126, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3351868128638653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4035704271926068, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9114053745407197, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1211740218879373, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7802375972477695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5843367025299834, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12790333330414294, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.22194060005054117, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.23632022061071833, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.46433909756973424, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.6210927086043012, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.10502799792487191, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.21619457376712847, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7057945907187201, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.47491621346885926, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6327453422824865, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0084955795888903, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0562646568724299, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.14267778983680213, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.03835513281817923, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6418700721078618, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7652569550832329, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9360613912158218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5750671219792827, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.27966764133596983, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9833475114974564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9763487225298773, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19054885280740774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6974683099721196, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.46433909756973424, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.0047756067755238, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.35438810278705146, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.03818768258806862, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5190949416514393, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.1457050064913146, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8429998991597005, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0084955795888903, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1945565340424253, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.45387514638186754, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2543939544520743, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3351868128638653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7396653457105797, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9360613912158218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.026555049466872923, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0015596602527763181, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.899145598232037, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7689375168089083, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5193179609764542, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.541483647721511, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.437383225312556, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.10218680010098541, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05859469044033183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.21619457376712847, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6325892034848014, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2318983567941374, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8429998991597005, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.847728856543867, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.163431625132471, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8683409121476533, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2996471825359126, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3351868128638653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7396653457105797, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9114053745407197, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09126967886321136, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.045399057741533855, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.2812477349608384, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0519366052017487, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19054885280740774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.541483647721511, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4962773377106943, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.10218680010098541, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05859469044033183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.21619457376712847, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7057945907187201, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.05634098264506404, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8429998991597005, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.26581080922547423, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7316684768761748, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.14267778983680213, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.22259239935353112, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3270330653126596, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7652569550832329, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5015113733043535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7761504858072928, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7802375972477695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5843367025299834, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6752671046712562, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6847430891107291, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.417701091410763, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5848341861921339, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.6210927086043012, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5603001658930383, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7568244429719438, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4878944718202724, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9124905785295334, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0051053609935257, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0084955795888903, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0562646568724299, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3070384928729042, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.10877347879486332, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.35024171193297654, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7396653457105797, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9360613912158218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.026555049466872923, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7075457200743408, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9833475114974564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0519366052017487, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19054885280740774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.197995574925546, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.437383225312556, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.25095247401086945, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6162044976306722, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.21619457376712847, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8426447904880743, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.10234668511863959, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.14519342688481474, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4946335444060879, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.01868228387649, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3645038828867444, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.03835513281817923, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6418700721078618, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7652569550832329, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9360613912158218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7761504858072928, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.27966764133596983, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9833475114974564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.768516768831843, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5836660323347813, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7056699753676221, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.46433909756973424, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3049878522467284, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8260021030753472, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.026763821213618977, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5190949416514393, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.1457050064913146, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3408147065740241, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.02718088500218678, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7644701938114074, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.45387514638186754, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.33078351003268924, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.055768424197044864, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7396653457105797, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9360613912158218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09584129698781156, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.178465212387509, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9375856858859186, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6700408962743372, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19054885280740774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.541483647721511, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.437383225312556, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.10218680010098541, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05859469044033183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.21619457376712847, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9527606214220168, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.05634098264506404, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8429998991597005, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.26581080922547423, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0562646568724299, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.45387514638186754, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2996471825359126, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3351868128638653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7396653457105797, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5511132181864986, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.35928181399977155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3007060576186973, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9833475114974564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0519366052017487, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6629191013755908, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.541483647721511, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.437383225312556, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2197859876216754, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.45516107768777114, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.024208747073140302, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.722103983220659, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5480179733353685, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6001723237417795, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7092410163002292, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0562646568724299, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.14267778983680213, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2996471825359126, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3351868128638653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7396653457105797, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9360613912158218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.026555049466872923, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.045399057741533855, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9833475114974564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0519366052017487, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5480551942274812, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.541483647721511, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.437383225312556, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5720220670571237, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1573208212368459, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.25302017706027, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9390066596706347, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.17966121532468637, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8429998991597005, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5101581775110706, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.248160171242858, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.45387514638186754, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6518173576576558, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5250518692337087, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8059460326746035, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8091850239833636, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.46837425640121233, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8144657008396072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3567637562419983, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2988473075461886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5480411345885778, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3625837941591126, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.460655958702481, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7116220366884098, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.357804979056566, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3505922728057587, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8215617710231864, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6537104254165078, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.016933434288272764, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8643481479421924, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.7993197354908426, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.4529469166695614, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7576886560788826, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1829559778779932, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8059460326746035, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.3372545223371817, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.688849082978425, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.38802661365214275, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1185622048727246, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.321427928056624, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5677011325862625, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9295514530153643, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4242689612214688, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8839481732409848, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9873436683513939, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6739671273256675, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4362651420827304, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7494382937380168, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1925585236012481, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.034461097282769, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.944111147177899, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3566155419070576, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2680894122885735, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6588360389619174, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7093865399005208, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0181452822446109, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.46837425640121233, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1515324985584692, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7899288615043936, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5871489341000149, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5801631606575866, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6646000237212575, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6987677532116283, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3005183317243217, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.12844856800931392, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.7159194516987126, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.14770976399644054, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7494382937380168, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8333735934974943, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.034461097282769, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.1202892915276705, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1262318822178896, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5255182541463206, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1829559778779932, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.33736957981387106, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.0874342833229367, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.06608090233255803, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.2721204044993915, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6463045102929785, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.602853169695807, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9762206907419332, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.745206574293491, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4242689612214688, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4508140844193584, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7861297107675574, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2199789974799802, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2481912645681503, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.708899864369537, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4488038009694102, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0701341616053988, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.45736952593746133, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.772578861339197, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6518173576576558, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5250518692337087, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.30850599414194524, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8091850239833636, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1841379171182003, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8144657008396072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0631807040974654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2988473075461886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5480411345885778, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3625837941591126, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.460655958702481, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.242774521250333, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.357804979056566, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1991793021125179, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.369951844237621, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6537104254165078, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.016933434288272764, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8643481479421924, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.7993197354908426, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.4362954381956583, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6518173576576558, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1829559778779932, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8059460326746035, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8406534804498116, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7259547136679678, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4534178603216017, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1605196477471319, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6342535871238446, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2178999160354826, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3979347084976219, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4242689612214688, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4508140844193584, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7861297107675574, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4359137462677358, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.283559544919988, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5794757605187537, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5888310742304468, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.034461097282769, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8008820025360545, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2725516999469249, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6518173576576558, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8516247914948469, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8059460326746035, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1607948133203805, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.054580441184433504, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6798356196354582, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3567637562419983, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4312056825194721, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5801631606575866, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6312268207720169, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6984171647254425, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8323390485437703, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.357804979056566, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0687096498598163, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.20050191149600372, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2834590225822156, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8661894977249265, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1055226930303164, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.26514696259507575, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4948126729843225, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.18523716629742543, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5250518692337087, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8059460326746035, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8091850239833636, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.46837425640121233, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8144657008396072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3567637562419983, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1802932752177397, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5480411345885778, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1748178173303294, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.460655958702481, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5916786686807984, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8116687570223906, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3505922728057587, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8215617710231864, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.29933196050564526, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.016933434288272764, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8643481479421924, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.7993197354908426, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.4529469166695614, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6518173576576558, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1829559778779932, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8059460326746035, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8406534804498116, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.688849082978425, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4534178603216017, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1605196477471319, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.602853169695807, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9762206907419332, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3979347084976219, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.15585500989055756, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4508140844193584, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7861297107675574, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0324953336111884, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3984949804070343, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7494382937380168, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9924866004090855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.034461097282769, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.45736952593746133, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.772578861339197, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9930988772618897, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4258319110883946, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.24225380246515268, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1607948133203805, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3355416384991484, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4601157159933498, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1605196477471319, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.21203345193995204, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5801631606575866, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.654162683304551, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.03818503024544928, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4508140844193584, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0934606906261537, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4072542871748932, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.16010593005789664, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4002147108294027, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8333735934974943, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1055226930303164, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.27362695956098815, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7439453746209717, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.01894041368102, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8091087253651001, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3373232592724148, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7662532195576777, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.019632448881853337, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7800448724470516, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4913240899145061, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0262943447182291, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7833728880697717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5177948426348863, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.25858825272531377, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8839481732409848, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7453734111807495, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.829701679216884, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.145447738195239, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4522255672067121, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3898746272490319, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.188984583890473, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5468723119307172, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3566155419070576, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9212998240997076, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1829559778779932, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8059460326746035, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4305832524312523, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31954955868920415, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.2721204044993915, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6463045102929785, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.602853169695807, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9762206907419332, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9206806842621522, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4242689612214688, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4519424493152449, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7861297107675574, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3408845840642407, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3984949804070343, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.708899864369537, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4488038009694102, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.903107270102232, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.45736952593746133, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.772578861339197, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6518173576576558, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5250518692337087, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8059460326746035, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8091850239833636, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.46837425640121233, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9203178637110317, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3567637562419983, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.22399223497289492, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.017307652212509295, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6646000237212575, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.39080175695082, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.518118565623864, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.0210833296745676, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.04925579507089384, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.14770976399644054, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2834590225822156, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.016933434288272764, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.034461097282769, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.8472784149704373, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3630764513372128, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1568370393669531, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6536172304962844, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3373232592724148, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.3372545223371817, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.019632448881853337, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.38802661365214275, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7207809704127022, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.321427928056624, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5677011325862625, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.745206574293491, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.22753909162132252, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8839481732409848, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8338862967401617, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.829701679216884, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7415719448715574, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4305475095866411, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1877306568845105, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7916912912990994, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8040824114684615, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3566155419070576, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6933818590916091, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1829559778779932, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8059460326746035, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0886849054542191, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8858593602130802, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.2721204044993915, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9503599372642337, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7194093366727365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1425759599091827, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6646000237212575, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4242689612214688, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41922805627216, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5175012812715202, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0875199037344134, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3984949804070343, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2834590225822156, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4488038009694102, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.034461097282769, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.45736952593746133, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9586441225611905, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1849723608387657, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1829559778779932, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7607185658636735, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8406534804498116, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.688849082978425, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4534178603216017, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.20896385557670344, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.602853169695807, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9507219789502397, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3979347084976219, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4242689612214688, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4508140844193584, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7861297107675574, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3408845840642407, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3984949804070343, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.708899864369537, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8333735934974943, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0701341616053988, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.544352488188866, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2725516999469249, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.751571087962359, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1829559778779932, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8059460326746035, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7939750974892656, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.688849082978425, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6798356196354582, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6463045102929785, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.602853169695807, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8762255541877586, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.745206574293491, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4242689612214688, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.1797755725356236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7861297107675574, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.259541053468298, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3984949804070343, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.708899864369537, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1639216650779284, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.034461097282769, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.1202892915276705, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.772578861339197, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6518173576576558, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6588360389619174, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.969678839497915, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0181452822446109, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.688849082978425, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4534178603216017, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3567637562419983, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6342535871238446, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8762255541877586, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3979347084976219, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6977087393652321, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41922805627216, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.357804979056566, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.3084147653234015, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.283559544919988, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2834590225822156, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.016933434288272764, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9031986623676729, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8008820025360545, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2725516999469249, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9930988772618897, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1829559778779932, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8059460326746035, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8406534804498116, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.688849082978425, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.2721204044993915, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6463045102929785, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6342535871238446, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9762206907419332, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3979347084976219, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4242689612214688, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4508140844193584, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7861297107675574, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7872298796100454, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3984949804070343, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.708899864369537, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4488038009694102, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.034461097282769, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5417232630629165, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.772578861339197, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9930988772618897, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6588360389619174, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8059460326746035, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.9904855839705347, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.688849082978425, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.2855660907549487, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0164088759608272, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.555724208271057, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8762255541877586, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.745206574293491, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2685622003410137, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5761603774388673, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7861297107675574, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1008206709300192, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.14770976399644054, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2834590225822156, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.342621859174094, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0701341616053988, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2352737061288683, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9586441225611905, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6518173576576558, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6119303330540877, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8059460326746035, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5366480676995882, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.688849082978425, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4534178603216017, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1605196477471319, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6342535871238446, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2178999160354826, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3605131636365252, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4242689612214688, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4508140844193584, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7861297107675574, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6739671273256675, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1122463520036443, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7494382937380168, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8333735934974943, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.034461097282769, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8008820025360545, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2725516999469249, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8473481105827028, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3915095590109623, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8059460326746035, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1607948133203805, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.46837425640121233, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9520602177855804, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1605196477471319, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.22399223497289492, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8762255541877586, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3640185561658749, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7733634654965618, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3005183317243217, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.08039383161228, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.259541053468298, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.2251292095258726, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.761921484427998, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7929145947773387, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.034461097282769, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.1202892915276705, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9566046174409011, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6518173576576558, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1829559778779932, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3373232592724148, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4513346648973067, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.688849082978425, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.041545515913168796, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1605196477471319, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7835678621770207, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2178999160354826, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3979347084976219, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.25858825272531377, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7206323246001998, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7861297107675574, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6739671273256675, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.0005401923806754, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.578260526480212, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1877306568845105, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7916912912990994, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7050002288118106, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3566155419070576, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.168387351379577, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2904153685228673, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8059460326746035, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0181452822446109, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3313458231137174, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6798356196354582, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1605196477471319, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6342535871238446, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2178999160354826, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3979347084976219, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3152930038596369, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0980981230618814, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.357804979056566, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6739671273256675, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5187549872843369, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7494382937380168, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8333735934974943, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.034461097282769, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8008820025360545, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9586441225611905, enabled: true}
species:
  - id: 98
    best_fitness: 10
    last_improved: 84
    created: 82
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028]
    representative:
      id: 9912
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.7955444899610546, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.5357065877963382, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.2592956235430495, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.3198337503198776, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.34205423683370617, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.9553018841946203, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.1347488788639341, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.24165725411483302, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -3.639831533790783, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.31874535487673733, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.3565959803503045, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.31111997209534004, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.0957664474214811, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.657313895922566, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.19974940555432985, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.0340464898444911, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.13526701084075488, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.3460148456241967, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -4.55718215186237, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.937868369287886, enabled: true}
  - id: 103
    best_fitness: 10
    last_improved: 87
    created: 86
    members: [10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10068, 10069, 10071, 10073, 10074, 10075]
    representative:
      id: 9956
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.2996471825359126, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.3351868128638653, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.7396653457105797, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.9360613912158218, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.6382546455600225, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.178465212387509, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.962271812247657, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.0519366052017487, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.1023119845874916, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.541483647721511, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.9572937522562512, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.10218680010098541, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.05859469044033183, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.169236495172951, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.6325892034848014, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.05634098264506404, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.8429998991597005, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.22155564978153547, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.3779647785531237, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.7091046783626136, enabled: true}
  - id: 106
    best_fitness: 10
    last_improved: 91
    created: 89
    members: [10076, 10077, 10078, 10079, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10098, 10099]
    representative:
      id: 9944
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.6518173576576558, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.8091087253651001, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.8059460326746035, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.4020660645660596, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.10258411444540542, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.8144657008396072, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.1511355623903015, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.1909382220850961, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.8762255541877586, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.6377909274258193, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.4242689612214688, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.0683521601175237, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.0050397357666483, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.6739671273256675, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.141545396773757, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.8164798349347735, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.8333735934974943, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.173092755426131, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.817613874126508, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.1235341812317765, enabled: true}
  - id: 118
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10040, 10049, 10067, 10070, 10072]
    representative:
      id: 10040
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.03835513281817923, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.1439641711758675, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.7652569550832329, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.602803912836067, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.942242150969686, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.49589243292348173, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.9833475114974564, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.8659376423617986, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.232548109796612, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.4681460828922215, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.46433909756973424, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.6557787833214342, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.05859469044033183, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.026763821213618977, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.4878944718202724, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 2.1457050064913146, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.8429998991597005, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.6175391970595467, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.873739152069585, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.45387514638186754, enabled: true}
  - id: 119
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10080, 10088, 10097]
    representative:
      id: 10080
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.6518173576576558, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.5250518692337087, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.30850599414194524, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.8091850239833636, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.1841379171182003, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.8144657008396072, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.0631807040974654, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.2988473075461886, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.5480411345885778, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.3625837941591126, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.460655958702481, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.242774521250333, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.357804979056566, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.1991793021125179, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.369951844237621, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.6537104254165078, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.016933434288272764, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.8643481479421924, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.7993197354908426, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.4362954381956583, enabled: true}
  - id: 120
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10089]
    representative:
      id: 10089
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.1568370393669531, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.6536172304962844, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.3373232592724148, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.3372545223371817, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.019632448881853337, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.38802661365214275, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.7207809704127022, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.321427928056624, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.5677011325862625, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.745206574293491, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.22753909162132252, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.8839481732409848, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.8338862967401617, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.829701679216884, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.7415719448715574, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.4305475095866411, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.1877306568845105, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.7916912912990994, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.8040824114684615, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.3566155419070576, enabled: true}
champion:
  fitness: 10
  generation: 3
  genome:
    id: 383
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7343462214970423, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.21330196171580718, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4318794803935397, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.19981064138004861, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.213406555963855, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1435538831487697, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9902217041216193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.026462845784725575, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3781624769457883, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7667921065480408, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2772984775523112, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.952397521835916, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3530627071236223, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7594657342073563, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.38994095676954155, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14868567189083015, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2617596134205753, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.36675721218107404, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3237768729977437, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6118151962870073, enabled: true}
history:
  - [0, 2.3445073055965406, 0.03142463015963852, 0.24563054230299114, 0, 92, 3, 5.7, 20, 0]
  - [1, 5.8112413615221605, 0.15042635020297854, 0.7740829893834963, 0, 155, 3, 5.4, 20, 0]
  - [2, 5.8112413615221605, 0.17065840504497942, 0.8673977732046747, 0, 200, 10, 5.7, 20, 0]
  - [3, 10, 1.1795900521900295, 2.384811473575652, 0, 383, 4, 5.4, 20, 0]
  - [4, 10, 0.6611243053410157, 1.8480562890889065, 0, 400, 3, 5.1000000000000005, 20, 0]
  - [5, 10, 0.7734634485930857, 1.9148098980210753, 0, 500, 2, 4.800000000000001, 20, 0]
  - [6, 10, 0.6176164623270032, 1.6817995765689224, 0, 600, 9, 5.1000000000000005, 20, 0]
  - [7, 10, 0.7390958413292112, 1.767039763309524, 0, 730, 10, 5.4, 20, 0]
  - [8, 10, 1.2334367141925504, 2.2564578420413026, 0, 800, 6, 5.7, 20, 0]
  - [9, 10, 1.3995978798614592, 2.262474445959222, 0, 900, 5, 5.7, 20, 0]
  - [10, 10, 1.266571320092861, 2.110623203942417, 0, 1000, 6, 6, 20.01, 0.01]
  - [11, 10, 1.3619521968665564, 2.4776194894363606, 0, 1100, 6, 6.3, 20, 0]
  - [12, 10, 2.3023876648336885, 3.1664116640095417, 0, 1201, 4, 6, 20, 0]
  - [13, 10, 2.022993261038407, 2.749016867322398, 0, 1300, 4, 5.7, 20, 0]
  - [14, 10, 2.0297120267503157, 2.802069467257686, 0, 1400, 8, 6, 20, 0]
  - [15, 10, 1.7811233123011354, 2.694754803990649, 0, 1516, 7, 6.3, 20.01, 0.01]
  - [16, 10, 1.5179548007099675, 2.4967851652766395, 0, 1600, 6, 6.6, 20, 0]
  - [17, 10, 1.6290273874726169, 2.2469623612752825, 0, 1700, 5, 6.6, 20, 0]
  - [18, 10, 1.3350970911146691, 2.2329009365969337, 0, 1800, 7, 6.8999999999999995, 20, 0]
  - [19, 10, 1.3760830592066569, 2.3892998817211515, 0, 1900, 5, 6.8999999999999995, 20, 0]
  - [20, 10, 2.046126307024345, 2.604812275828909, 0, 2017, 4, 6.6, 20, 0]
  - [21, 10, 1.2913816543506127, 2.363082586721015, 0, 2128, 3, 6.3, 20, 0]
  - [22, 10, 1.608936859646827, 2.379441583021999, 0, 2235, 5, 6.3, 20, 0]
  - [23, 10, 1.2602050101654605, 2.168297216647879, 0, 2327, 4, 6, 20, 0]
  - [24, 10, 1.2467461773511461, 2.1941330209590655, 0, 2422, 4, 5.7, 20, 0]
  - [25, 10, 1.2924834906556426, 2.4310071839429384, 0, 2514, 5, 5.7, 20, 0]
  - [26, 10, 1.8636308048509806, 2.8483427987421828, 0, 2633, 7, 6, 20, 0]
  - [27, 10, 1.6829360595708676, 2.56773611300695, 0, 2718, 6, 6.3, 20, 0]
  - [28, 10, 1.8249789345576855, 2.6743573377820202, 0, 2816, 7, 6.6, 20, 0]
  - [29, 10, 1.4835516105888937, 2.6197774391697997, 0, 2915, 6, 6.8999999999999995, 20, 0]
  - [30, 10, 1.4913587730717555, 2.6576172629343198, 0, 3000, 4, 6.6, 20, 0]
  - [31, 10, 1.7724539497347058, 2.747178657472774, 0, 3100, 5, 6.6, 20, 0]
  - [32, 10, 1.5021029773850807, 2.5861830784956092, 0, 3200, 5, 6.6, 20, 0]
  - [33, 10, 2.1397007243930166, 2.967248932982967, 0, 3300, 4, 6.3, 20, 0]
  - [34, 10, 1.818586149275095, 2.7403424321373513, 0, 3400, 6, 6.6, 20, 0]
  - [35, 10, 1.5474247315905652, 2.448707751022656, 0, 3500, 5, 6.6, 20, 0]
  - [36, 10, 0.8988995623852379, 2.0838301544006277, 0, 3600, 6, 6.8999999999999995, 20.01, 0.01]
  - [37, 10, 1.5654342815991205, 2.6991736582385584, 0, 3700, 5, 6.8999999999999995, 20.15, 0.13]
  - [38, 10, 2.0156032349408353, 2.8429178921954112, 0, 3800, 4, 6.6, 20.08, 0.07]
  - [39, 10, 1.6481223898436497, 2.88221586603905, 0, 3900, 5, 6.6, 20.25, 0.19]
  - [40, 10, 1.867347714391821, 2.825317578527278, 0, 4000, 6, 6.8999999999999995, 20.11, 0.09]
  - [41, 10, 1.3769730276610435, 2.456744934150522, 0, 4100, 6, 7.199999999999999, 20.56, 0.54]
  - [42, 10, 1.7584325824247522, 2.89544759903752, 0, 4200, 5, 7.199999999999999, 20.07, 0.07]
  - [43, 10, 1.7507315175258609, 2.719968045870008, 0, 4300, 5, 7.199999999999999, 20.32, 0.27]
  - [44, 10, 1.3426123170179383, 2.462302227882155, 0, 4400, 4, 6.8999999999999995, 20.14, 0.12]
  - [45, 10, 1.5750410231798524, 2.69786857573723, 0, 4500, 4, 6.6, 20.29, 0.21]
  - [46, 10, 2.3442794659922366, 3.168063728532542, 0, 4600, 4, 6.3, 20, 0]
  - [47, 10, 1.7970154152810174, 2.6351400594772403, 0, 4700, 4, 6, 20, 0]
  - [48, 10, 1.4863079995318669, 2.4200671632090995, 0, 4800, 7, 6.3, 20, 0]
  - [49, 10, 1.521094026037619, 2.3146830725519405, 0, 4900, 10, 6.6, 20, 0]
  - [50, 10, 2.291440850767752, 2.874168119997901, 0, 5000, 6, 6.8999999999999995, 20, 0]
  - [51, 10, 1.8968739097971232, 2.9560319692793886, 0, 5100, 6, 7.199999999999999, 20, 0]
  - [52, 10, 2.0015455142694223, 2.697827525907919, 0, 5200, 8, 7.499999999999999, 20, 0]
  - [53, 10, 1.7006681560709032, 2.539240013452448, 0, 5300, 7, 7.799999999999999, 20, 0]
  - [54, 10, 1.575133757389079, 2.7418804860509134, 0, 5400, 5, 7.799999999999999, 20, 0]
  - [55, 10, 1.7369223474734046, 2.804114766941718, 0, 5500, 4, 7.499999999999999, 20, 0]
  - [56, 10, 1.5866017979902016, 2.7167061867919737, 0, 5600, 4, 7.199999999999999, 20, 0]
  - [57, 10, 1.8443177002312323, 2.6613013349815327, 0, 5700, 4, 6.8999999999999995, 20, 0]
  - [58, 10, 1.7856310646535796, 2.8054056893836803, 0, 5800, 4, 6.6, 20, 0]
  - [59, 10, 2.0215832798580773, 2.7427822181109747, 0, 5900, 4, 6.3, 20, 0]
  - [60, 10, 1.3868373785915336, 2.5422500831106327, 0, 6000, 4, 6, 20, 0]
  - [61, 10, 1.4596826600726738, 2.649685968581524, 0, 6100, 10, 6.3, 20, 0]
  - [62, 10, 1.7309145095262053, 3.021763879078313, 0, 6200, 5, 6.3, 20, 0]
  - [63, 10, 1.6424989889890023, 2.851246658842426, 0, 6300, 9, 6.6, 20, 0]
  - [64, 10, 1.4611422442391164, 2.511737164697476, 0, 6400, 9, 6.8999999999999995, 20, 0]
  - [65, 10, 1.9456013355580601, 2.8015403753784374, 0, 6500, 8, 7.199999999999999, 20, 0]
  - [66, 10, 1.7615940653427211, 2.980391576785012, 0, 6600, 6, 7.499999999999999, 20, 0]
  - [67, 10, 1.8434508441730246, 2.8383686224869353, 0, 6700, 6, 7.799999999999999, 20, 0]
  - [68, 10, 1.6996801800305779, 2.5920096623897972, 0, 6800, 6, 8.1, 20, 0]
  - [69, 10, 1.462107252416508, 2.5875464918583537, 0, 6900, 7, 8.4, 20, 0]
  - [70, 10, 1.5891251922620264, 2.3725138216506307, 0, 7000, 5, 8.4, 20, 0]
  - [71, 10, 1.2945512607886287, 2.3075991817669297, 0, 7100, 6, 8.700000000000001, 20, 0]
  - [72, 10, 1.8829079587791886, 2.6046229238201093, 0, 7200, 6, 9.000000000000002, 20.01, 0.01]
  - [73, 10, 1.9374962374597084, 2.360890678876044, 0, 7300, 5, 9.000000000000002, 20, 0]
  - [74, 10, 1.6576187721580486, 2.3475022347453582, 0, 7400, 4, 8.700000000000001, 20, 0]
  - [75, 10, 1.2613959575387081, 1.7719824486917908, 0, 7500, 3, 8.4, 20, 0]
  - [76, 10, 1.0811545643939808, 1.9064368730648773, 0, 7600, 2, 8.1, 20, 0]
  - [77, 10, 1.3906371517745595, 2.319870736766954, 0, 7700, 3, 7.8, 20, 0]
  - [78, 10, 1.4828142212797173, 2.607967588890138, 0, 7800, 2, 7.5, 20, 0]
  - [79, 10, 1.4843669180558408, 2.603980181320122, 0, 7900, 4, 7.2, 20, 0]
  - [80, 10, 1.3624584418720045, 2.2359911164633672, 0, 8000, 6, 7.5, 20, 0]
  - [81, 10, 1.193745389442334, 2.1799819026364218, 0, 8100, 3, 7.2, 20, 0]
  - [82, 10, 0.9043459057008341, 1.8396503852369344, 0, 8200, 4, 6.9, 20, 0]
  - [83, 10, 1.2043811270808131, 2.198026381715246, 0, 8300, 5, 6.9, 20.01, 0.01]
  - [84, 10, 1.8641891361320047, 2.8607906321670624, 0, 8400, 6, 7.2, 20, 0]
  - [85, 10, 2.0327494837633817, 2.974076322857075, 0, 8500, 5, 7.2, 20, 0]
  - [86, 10, 1.7076080255414654, 2.7562938962075023, 0, 8600, 4, 6.9, 20, 0]
  - [87, 10, 1.4785691445454625, 2.657264355888088, 0, 8700, 6, 7.2, 20, 0]
  - [88, 10, 2.012258406231353, 3.064402312114533, 0, 8800, 6, 7.5, 20, 0]
  - [89, 10, 1.5472878601527111, 2.7108768659114992, 0, 8918, 6, 7.8, 20, 0]
  - [90, 10, 1.4902796229494746, 2.354798961893728, 0, 9000, 4, 7.5, 20, 0]
  - [91, 10, 1.0996694481708118, 2.040909820584713, 0, 9151, 7, 7.8, 20.02, 0.02]
  - [92, 10, 1.5752994534537066, 2.625028939822033, 0, 9235, 4, 7.5, 20.02, 0.01]
  - [93, 10, 1.2065316268024888, 2.217356933627892, 0, 9300, 4, 7.2, 20, 0]
  - [94, 10, 1.4712628643837664, 2.478110364202938, 0, 9400, 4, 6.9, 20, 0]
  - [95, 10, 1.874876325973112, 2.821836141648635, 0, 9500, 5, 6.9, 20, 0]
  - [96, 10, 1.4665691241526, 2.572481277186841, 0, 9600, 4, 6.6000000000000005, 20, 0]
  - [97, 10, 1.4105189006886432, 2.6938710370501404, 0, 9700, 7, 6.9, 20, 0]
  - [98, 10, 1.3423455225486256, 2.5469190003984847, 0, 9800, 6, 7.2, 20, 0]
  - [99, 10, 2.071661387143805, 3.038335521205333, 0, 9900, 4, 6.9, 20, 0]
# checksum 9593b16a02e3b717
