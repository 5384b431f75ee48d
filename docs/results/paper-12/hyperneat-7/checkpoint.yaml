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

rng: 14847534534282405091 17507477675516597105 14403144766548731753 17892490550946414768 1693292902270483631 643834414320527087 11451704374293001353 5993771151859467121 2293603457561066143 17334379017671937424 15150382315897286994 5400765208164958453 8659855246209333630 6986246071994686084 10943454257310538549 6705707177974511004 7688370399539913050 10930406953357657338 8591663188415606890 6296678356904821901 4061141913924699373 8469514051615958715 225261144702920592 14486176977694450740 2842402174858285656 10359209901919925210 1330077101984417992 12622198332446133255 13241413759517325628 18158934401851038531 203995617678319655 3802547935843122212 18212761719647092879 5970697238837954458 10736829872429212403 9935224818030864694 5429412432071798482 5021313883747806854 4504161863402874573 14080475351781215469 3615798088996273310 906939086671791692 13181746551206406173 9399253082326347631 17331460846222696214 13487463101635603415 14617967581496234716 3489291988569783507 6795014918360043791 16992782213913907909 5642660901858106967 5434840545302564306 11319088954783899275 13833672509331740636 2085905718426858006 10165825736330845639 7038087765001657871 550411644528540705 681780515187952375 12322513376375616768 8031258797733127296 8455175598121776270 3283932093478540281 5369334450700218867 1539104090826134640 4636271158553148326 15927069498301033701 3053085557931036446 1544669003723828212 17091383087926683355 9082822859660582101 16208621114621429086 18120018981253386050 6384607371834791643 9477918570342705763 13246243665415876007 17609703987401983333 621564904325932151 17018848732558245602 15668900662122560992 16887829642312316426 7328567299656490 8279845882383546848 12574119320963361753 5084038170161221470 5971529305415985709 17994512626199337010 11622577816037806608 16950110045063570804 3330982753290559383 3829601098582036622 9477503242583587786 11151882288013307611 6964747380143732486 4218480460311156264 14587751047359682544 12085957375620848117 8240290855011356319 10283117799178387008 1751587441892340730 9328407865189936926 1774752493375248036 4409800248103813375 436947228395094353 8650252483697775031 16256196365726624183 10988552363298966662 13091449450473136728 113400230030469510 3391910620404363971 7485496086506660110 5713545545740429556 5478589901848940565 9657151275849049038 1509278440954940983 11327028132503030777 820100560248537264 14205045795434215642 14724484114769686790 17556313125618496328 17086501028560823501 2676849936080187182 7829892871742645555 17463600705743635254 973665116273438815 2732741028809845653 1960718097871013226 9796930078122943469 14654245568531035999 2736511736587525122 1351768768873820091 17591146806869837543 4590275641242627040 5207299026867578733 18087588796211294614 13571595948202211510 1807111193447819835 11914229024857930806 3589672379050905032 5373708807141422527 10660379781043606808 5232570774687978756 4903631056814963049 18306103088957861134 2260941953574881362 4875373638891609023 14393917871568423177 8334608557520575211 16322643182416434280 5831421866100906075 10199175440714838408 7636635392995205334 16035328137081486233 15014511173774311260 6254507116598218571 7005226169387543395 15769150035628915726 2550811450930840955 12106914152361549906 14887033265854506012 10707643536520069554 16927225050827830847 4220875220149253366 18322373939283448642 16893296361318698749 14626981814222284916 11221371427820892143 14462610196313601591 2300764814410652764 15672603458815626109 10072410007522343426 8882729915383300195 14000819461608215953 2232282198079832899 14417514045564626245 205162094060187517 6850406615708031839 1097523511052354564 17677038236231309316 5580349434375774445 17459923073264086460 2368112665913904610 2544633584264342390 2139563651055534808 17944347698708895548 735108478946366814 8656676648202461081 14063523629836918383 6124562237475518887 4919521888780757320 17452556359431209160 6727402197503356576 17490213497203207284 12242480208011385359 10904833091797915080 3880208633423584688 10672724985663342776 1686360602651443046 8923897378436770198 12996113906315773361 13012153374270383061 2896029008871043567 10072200548550691862 479910471688687663 4806833938478821983 5989699837738267004 4192765290919918779 10024076505488886558 10371467805163430601 5481350580168721123 17918111610417413508 2480069357935456018 4611747886821864034 4378979379097732178 16434408873221897982 655968518687617515 16287561140125997595 14999109302998916567 5321462826067478873 11824663212708651158 13736345585685471900 2862207268328454602 6798458071859424200 17652111040473934376 4634713177426053356 10611433503487318839 18163435529507911218 18098848562241740394 13414640533810453456 6305234402371438112 1559171913244042909 12973569056457338792 8717649838943250653 3821712365281728885 14492519450766119429 1144448977489826420 7104533384332092027 2315237377952340748 11893511680228208858 1169002266867661776 12575940486538375903 2597847074668884082 9633111038966264391 12349986436391385199 12164683795682628149 12374889564275202277 13701401199979960246 17904302419111195198 8993400896944992389 14398282397921984639 15231190884461146779 8888593562723235395 18284690017481137979 1418049517528809408 16444958915628829991 2852280873614856785 4021169764857666937 12593728321401272061 6786837380849435114 12959696592267633209 7108660393245499386 4353465982968582332 10185873165073050486 11821007568106605032 12424646653269988246 2952795063029936133 17331817745594452697 7733290382828855902 17292279494840946950 17152104683017538406 7193137480876512099 4397621253133262509 2459667836193041743 7091328522743983851 259592405952699967 10594309955172552024 16246160023999696870 11524438552775077859 58863484904069949 11452754343059320240 4116457909418209904 14026445993190994812 14104565298700302059 2434403764334462157 14144917826726724187 4680111201782180476 12429882348825390997 1565030052654888076 6129905440622795475 8871726720836686479 9980991219594105452 5694324755318414653 6840616928314976222 17930289978036101411 11815662836959301290 15887309848725631927 7182354181407220063 12350149410982870413 17442145862710368780 4643977987507290649 12810617576139263294 3640669557136650064 14782020766930886322 14379014918138761882 15649703939246010877 14215717841671063358 9878250651120482784 16174218326531605786 5598916103377420343 14481045726350532682 9736288655578448698 12036757526824665339 57
next_genome_id: 10100
next_species_id: 24
threshold: 6
innovations:
  next_node: 13
  next_innovation: 22
  connections: [[0, 5, 0], [0, 6, 5], [1, 5, 1], [1, 6, 6], [1, 7, 10], [1, 8, 12], [2, 5, 2], [2, 6, 7], [2, 9, 14], [3, 5, 3], [3, 6, 8], [3, 10, 16], [4, 5, 4], [4, 6, 9], [4, 11, 18], [4, 12, 20], [7, 5, 11], [8, 6, 13], [9, 6, 15], [10, 5, 17], [11, 6, 19], [12, 5, 21]]
  splits: [[1, 5, 7], [1, 6, 8], [2, 6, 9], [3, 5, 10], [4, 5, 12], [4, 6, 11]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5337965649182695, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1885194455813575, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2460428834502872, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0678001268536006, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8225551238465854, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7312528565296416, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8461560219100548, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.500201948612159, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4974729848774571, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.14762058896884464, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9459441508902819, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5123324122233246, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.24018536046198657, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.22363961581404423, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.4877301485270835, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20704034412088565, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1985333788245542, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.962310826393908, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9550071480373021, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.23827788365221378, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.46380186247863187, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0610428890203953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5346579772956715, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1826544638150414, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.789870654622724, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.02517218332976548, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5978796186734143, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.360773844877453, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8093051008496327, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.21897388876665771, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2183443105693796, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3789162183846527, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.160887858019866, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.22363961581404423, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1397283868749537, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.02517218332976548, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5978796186734143, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.698446831626425, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8496252465345085, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6442725136503746, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.630640504618321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8893569631420019, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.36060988751819323, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7328846429552884, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.603128591033742, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8258040956270304, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1833093106172816, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.57542282908756, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15538359562555215, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.21897388876665771, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.630640504618321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8893569631420019, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.670912470760237, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4899020787955468, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3318487765011087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8258040956270304, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.648301502613128, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.735563625297959, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15538359562555215, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6547746907467303, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.630640504618321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2932384672134358, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.36060988751819323, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.530173515812826, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.21312200349024657, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8258040956270304, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4242686529279234, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.57542282908756, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.37187580962963407, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.21897388876665771, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5337965649182695, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.473359013614914, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35112253316155817, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8532984274031481, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.789870654622724, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4025269918376034, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1985333788245542, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.688937650267972, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8093051008496327, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.23827788365221378, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5337965649182695, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0610428890203953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2460428834502872, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8112644297283356, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.789870654622724, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6063388484360194, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8461560219100548, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.360773844877453, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8093051008496327, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.23827788365221378, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.630640504618321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0280591592793926, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35112253316155817, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8532984274031481, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.5762930797149375, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.25300015788233104, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5968156915315346, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5024434381203868, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5763709632181213, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.21897388876665771, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5337965649182695, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0116709716201628, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2460428834502872, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0678001268536006, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1397283868749537, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8258040956270304, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.0812097240116008, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.500201948612159, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15538359562555215, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38739081561280786, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8604211034513518, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8682937796309558, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2539441033744011, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7106186679816601, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.915644599951487, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.39854139800815686, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.086471238281698, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.539506001493803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2194978226207036, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.21897388876665771, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.630640504618321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5960993425428516, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4110663775183442, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4447325383689502, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1157117721682708, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.643357827182371, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.512053954137706, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.9430169448185524, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15538359562555215, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8765284127061442, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5337965649182695, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6216671605898947, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.36060988751819323, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7328846429552884, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1157117721682708, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9460788287809571, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1833093106172816, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.57542282908756, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.619794264333347, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18855889801036763, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.630640504618321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2051476905667957, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.29160520428866443, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8642927693832962, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.2506713600551733, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8258040956270304, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1446216605048356, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.645686809491622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15538359562555215, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2435450535431672, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07924335422575222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6130803011261912, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5656619278073642, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.22363961581404423, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6193722706407585, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8258040956270304, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.01275015518017697, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.500201948612159, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15538359562555215, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.14762058896884464, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.630640504618321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.39274473896116324, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1022496875276215, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0678001268536006, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.043661389676767, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2722567837546808, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5968156915315346, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.08638778010357395, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.06541295426225502, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.21897388876665771, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.93981994514969, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0610428890203953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35112253316155817, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8532984274031481, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.789870654622724, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20704034412088565, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5932108247377812, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.360773844877453, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8093051008496327, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.053562400608666266, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5337965649182695, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2648580953563022, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.160887858019866, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.22363961581404423, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1397283868749537, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8694553123742516, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8461560219100548, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.028624616128351, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4974729848774571, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6442725136503746, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.11075422881229957, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.498320225629635, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2460428834502872, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.22363961581404423, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.4877301485270835, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8258040956270304, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1985333788245542, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.500201948612159, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15538359562555215, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.14762058896884464, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5337965649182695, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1885194455813575, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2460428834502872, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5749775714410807, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.684016333837213, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.39933361144041263, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1985333788245542, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.9415087226011503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15538359562555215, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7016209043675826, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.93981994514969, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0610428890203953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35112253316155817, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9480472092088954, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1467537302419264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1620558310569398, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5968156915315346, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.055804740176994, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4072425067919534, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.21816977686849048, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.630640504618321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0280591592793926, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1782250096506597, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8532984274031481, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1397283868749537, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20704034412088565, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5968156915315346, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.798415604005648, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2541224082417268, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.21897388876665771, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5337965649182695, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5123324122233246, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35112253316155817, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8532984274031481, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.4430092113126487, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8258040956270304, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6421360781975205, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.393983585798942, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15538359562555215, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4203773988126188, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.630640504618321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1885194455813575, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.880011562795234, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4468303832780023, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.789870654622724, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.15860585103439473, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.697838729114002, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.270897132426379, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2836759318133195, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.23827788365221378, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07924335422575222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8682937796309558, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.323560586918337, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8532984274031481, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.7738960624461857, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7893560460106515, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5968156915315346, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.593517468432694, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8244054045781316, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.21897388876665771, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2183443105693796, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2648580953563022, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.36060988751819323, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.22363961581404423, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1157117721682708, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8258040956270304, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.22822604890676, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.301698999923987, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15538359562555215, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6442725136503746, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.41578354948677654, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6494154114124849, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2460428834502872, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.222836728849652, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.444395953816684, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5213912918558795, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.198407568724851, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.119264336122562, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4974729848774571, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.21897388876665771, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9862330523504039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1885194455813575, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2460428834502872, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14596027697250658, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5909812282808036, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7312528565296416, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8461560219100548, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.500201948612159, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7158750501067329, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.14762058896884464, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07924335422575222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8682937796309558, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.323560586918337, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8277933750549165, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1397283868749537, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1620558310569398, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5968156915315346, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.593517468432694, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8244054045781316, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.21897388876665771, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5337965649182695, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0510115198573418, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6754878722733675, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.36827217428763803, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1397283868749537, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1620558310569398, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5968156915315346, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.9415087226011503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13372060659114593, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18855889801036763, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2119249764674251, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.028587253709899563, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8441333049589939, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4031386412342297, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11921023982638324, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.02517218332976548, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5978796186734143, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.086064974077204, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8496252465345085, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3757839946029261, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.630640504618321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1885194455813575, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9576321699228956, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1826544638150414, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.270290907082012, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2144175408540085, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1257062066298922, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.270897132426379, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4974729848774571, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.21897388876665771, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.296129700186793, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0280591592793926, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.323560586918337, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.18339315575043502, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8225551238465854, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.39854139800815686, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5467830388132535, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.360773844877453, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4140757600089415, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.43409438267195055, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.630640504618321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9295805217831252, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6862262738337879, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8532984274031481, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7762665217708207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5184919752831726, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.086471238281698, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.372169016552241, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8093051008496327, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.21897388876665771, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5712387744649625, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1885194455813575, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.670912470760237, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4899020787955468, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.789870654622724, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5832290988294802, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2503007225598584, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.735563625297959, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13372060659114593, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8157242022865691, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2905395745070662, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.490447569211617, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8441333049589939, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1826544638150414, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1471544205052817, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.15860585103439473, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5978796186734143, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.635950853983215, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2836759318133195, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45790278457892925, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5337965649182695, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5266923701798625, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3124781380680228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.22363961581404423, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.789870654622724, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8258040956270304, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1985333788245542, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.360773844877453, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15538359562555215, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3173618188369657, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.630640504618321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7627532398980135, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4629640832428248, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8532984274031481, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.086394396579078, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20704034412088565, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.749764279479316, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.360773844877453, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2979766990620858, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.21897388876665771, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.93981994514969, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0610428890203953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.323560586918337, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.730302848743102, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1397283868749537, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20704034412088565, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5968156915315346, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.4471292253528074, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8093051008496327, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.21897388876665771, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9758543940508975, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5559388560615135, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8441333049589939, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1826544638150414, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.845999027705608, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.02517218332976548, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.494837981383095, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.075551470885459, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13372060659114593, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2435450535431672, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.36080288119198956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.028587253709899563, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5900395159544244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1826544638150414, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.053969755649682, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.02517218332976548, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.123141972561112, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.698446831626425, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8496252465345085, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.21897388876665771, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9422851984681229, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5565772422626964, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2460428834502872, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.22363961581404423, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9769633773446795, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3764532025301688, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1985333788245542, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.500201948612159, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15538359562555215, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.08855725871294093, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5337965649182695, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1885194455813575, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.571025632263676, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5749775714410807, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.0893087409255804, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1356126038112483, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2503007225598584, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.9415087226011503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13372060659114593, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18855889801036763, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5337965649182695, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2648580953563022, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2460428834502872, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0678001268536006, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.5699635951949564, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7312528565296416, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8127594618711751, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.57542282908756, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.061895982847551545, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6442725136503746, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9758543940508975, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3235864567218774, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.530221785957598, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.014771044816756174, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.789870654622724, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1620558310569398, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0235088111149522, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.645686809491622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2459222756403621, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2435450535431672, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.06381683730884546, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2663743242552226, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6862262738337879, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.41833064788020213, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.69638878331588, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5184919752831726, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.086471238281698, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.905857886827952, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4140757600089415, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18855889801036763, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07924335422575222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8893569631420019, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4110663775183442, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4899020787955468, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.0200243838814003, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8258040956270304, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.648301502613128, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.055804740176994, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8990028662110683, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6547746907467303, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5337965649182695, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1885194455813575, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2460428834502872, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5749775714410807, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.789870654622724, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.39933361144041263, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2503007225598584, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.500201948612159, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13372060659114593, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5006461253946695, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.06381683730884546, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2663743242552226, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9615936263023015, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.41833064788020213, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8225551238465854, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5143053337510295, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.086471238281698, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.350499011359245, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.0670249206503524, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18855889801036763, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.36080288119198956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11246286909324056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2635372097177295, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1826544638150414, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1471544205052817, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.02517218332976548, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5978796186734143, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.698446831626425, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8496252465345085, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.21897388876665771, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.22616280697568836, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9863290960033384, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9113412781276097, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8532984274031481, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6182195696624557, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.035732613995935525, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2503007225598584, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.645686809491622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9201528791842668, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2435450535431672, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7673771451852054, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7495617262936511, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1022496875276215, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1826544638150414, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.444395953816684, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5213912918558795, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8461560219100548, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.500201948612159, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.046043188998112, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.23827788365221378, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.37461373030299194, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6490036984795409, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1022496875276215, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.56029850700706, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.043661389676767, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.15860585103439473, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5968156915315346, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.593517468432694, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8244054045781316, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.23827788365221378, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5337965649182695, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2591419665106892, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2460428834502872, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.22363961581404423, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1397283868749537, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8258040956270304, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5968156915315346, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.500201948612159, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15538359562555215, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.35384058094206927, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.202209109508356, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5723543023593647, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35112253316155817, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8532984274031481, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.789870654622724, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20704034412088565, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5968156915315346, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.360773844877453, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.30678690172165884, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.720099792738625, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5305819401340449, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1885194455813575, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8732918735157271, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4899020787955468, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.2904383384380234, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.11738735764312658, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.648301502613128, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.735563625297959, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15538359562555215, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6547746907467303, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.93981994514969, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0280591592793926, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35112253316155817, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8532984274031481, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.789870654622724, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20704034412088565, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5968156915315346, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.360773844877453, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8093051008496327, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8282776653596519, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.36080288119198956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.028587253709899563, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8441333049589939, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.03557378938906852, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.254858022397258, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.39854139800815686, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5978796186734143, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.698446831626425, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.589169825203061, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.160110516025419, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.36080288119198956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3468761755739624, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8441333049589939, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9853972446075879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.4324880428449784, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.02517218332976548, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5978796186734143, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.954590152028823, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8496252465345085, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.21897388876665771, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07924335422575222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8682937796309558, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4502092885236064, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.56029850700706, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.2904064143066325, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1620558310569398, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.027960713221038, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.593517468432694, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3943786931756064, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0809752551365315, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07924335422575222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1885194455813575, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4110663775183442, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.660953230578185, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.0200243838814003, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1620558310569398, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0235088111149522, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.055804740176994, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.756412576266499, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.23827788365221378, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2380022762085874, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3175812616337628, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35112253316155817, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6962244579285407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.789870654622724, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.035732613995935525, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.375002106713788, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04764142371625235, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4572607769673607, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18855889801036763, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.36080288119198956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.028587253709899563, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8441333049589939, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1826544638150414, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1471544205052817, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.02517218332976548, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5978796186734143, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.323822351500518, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8496252465345085, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.09990684306592018, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2183443105693796, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2648580953563022, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1676856226004233, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.22363961581404423, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.9245880930468564, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8258040956270304, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9791216829647673, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.57542282908756, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1340839560539106, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6442725136503746, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07924335422575222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1885194455813575, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4110663775183442, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.074427632134484, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.0200243838814003, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1620558310569398, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.027960713221038, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.055804740176994, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8990028662110683, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.23827788365221378, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.06381683730884546, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2663743242552226, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6862262738337879, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6618919878019174, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.011436632868927, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7312528565296416, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8461560219100548, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.500201948612159, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4140757600089415, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18855889801036763, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.38652346988768826, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7624294694712583, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2460428834502872, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0678001268536006, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8225551238465854, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7312528565296416, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8461560219100548, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.500201948612159, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4974729848774571, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3188911139344127, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3782894983539147, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5723543023593647, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1022496875276215, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8532984274031481, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.4430092113126487, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.15860585103439473, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5968156915315346, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.173052712701984, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.30678690172165884, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.23827788365221378, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.44360063029496066, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8246528050215679, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4110663775183442, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4447325383689502, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.506822652079596, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1620558310569398, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0850854820773919, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.055804740176994, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0698345251665076, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4892922269996268, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1954278233970438, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.10161137257111219, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8441333049589939, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1826544638150414, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1471544205052817, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.02517218332976548, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5978796186734143, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.698446831626425, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8496252465345085, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7700685640421261, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8892121898865437, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0610428890203953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5864113671330172, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8532984274031481, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.4985553333645267, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20704034412088565, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5968156915315346, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.782268274731849, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8093051008496327, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1126351925663428, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5337965649182695, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1885194455813575, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03314349446440579, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5749775714410807, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1397283868749537, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1620558310569398, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5968156915315346, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.9415087226011503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13372060659114593, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38553383751885684, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1771237351590726, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5723543023593647, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35112253316155817, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10055032692591598, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.687488698598433, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.25300015788233104, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.335685023890802, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.247438831203212, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.30678690172165884, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.23827788365221378, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.93981994514969, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8682937796309558, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.323560586918337, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.23492680854830006, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.789870654622724, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1620558310569398, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5968156915315346, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.964704150980821, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8244054045781316, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.23827788365221378, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1771237351590726, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5898383708788982, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35112253316155817, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07377194632260205, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.202097757890489, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16824302357507023, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2503007225598584, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.393983585798942, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.49420557855391084, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2435450535431672, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.93981994514969, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0610428890203953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35112253316155817, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.553518997234419, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1358855917901647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7312528565296416, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1832199770111771, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.360773844877453, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7468269029052692, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2310793180216355, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9758543940508975, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5559388560615135, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.29160520428866443, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.014771044816756174, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.789870654622724, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.035732613995935525, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2503007225598584, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.645686809491622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13372060659114593, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2435450535431672, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0706541484589334, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3070853489327623, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.16476795347674056, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.014771044816756174, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1397283868749537, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8258040956270304, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2503007225598584, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.802822332981622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13372060659114593, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7698698981995937, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7484476822324053, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.4949791756068453, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.29160520428866443, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.014771044816756174, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.103652267553211, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.035732613995935525, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2503007225598584, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.023752074074494, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13372060659114593, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2435450535431672, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.36080288119198956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.028587253709899563, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8441333049589939, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4180462286988983, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1471544205052817, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.02517218332976548, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9338359703707091, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.65185519392971, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8496252465345085, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.21897388876665771, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.074032319547709, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8893569631420019, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.670912470760237, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8532984274031481, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.789870654622724, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8258040956270304, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.462344325927654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.8351449629533425, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15538359562555215, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.23827788365221378, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.630640504618321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7495617262936511, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1022496875276215, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8532984274031481, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.043661389676767, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.15860585103439473, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.36494467643244, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.500201948612159, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4974729848774571, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.23827788365221378, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07924335422575222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1885194455813575, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4110663775183442, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.47614296138119455, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.0200243838814003, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1620558310569398, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6418473871329728, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.055804740176994, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7835155088239694, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.23827788365221378, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5337965649182695, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8682937796309558, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35112253316155817, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.03557378938906852, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6422272599283398, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3429552665857538, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2503007225598584, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.593517468432694, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7363818411941974, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.21897388876665771, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.93981994514969, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2372967729792469, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35112253316155817, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5749775714410807, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.789870654622724, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.39933361144041263, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2503007225598584, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.9415087226011503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3702771690533344, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.23827788365221378, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5795711901803133, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0745730668759894, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.044380948670817766, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2733580168730093, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8225551238465854, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.39854139800815686, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1833093106172816, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.6000264499009047, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6093768632328465, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.21897388876665771, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3468553727115262, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5559388560615135, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.06722668589204478, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.014771044816756174, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6918722996270055, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.25300015788233104, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2503007225598584, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.4953067926214, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13372060659114593, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2435450535431672, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5677886778891748, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.0640037702056826, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2460428834502872, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1826544638150414, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.444395953816684, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5213912918558795, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.0812097240116008, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.6064606727155315, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15538359562555215, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12800399010375707, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.14901532524252592, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0610428890203953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35112253316155817, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8532984274031481, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.789870654622724, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1620558310569398, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5968156915315346, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.593517468432694, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5962625659496843, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.23827788365221378, enabled: true}
  - id: 10090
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
      - {innovation: 0, source: 0, target: 5, weight: 0.07924335422575222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0280591592793926, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2714279289905358, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8532984274031481, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.5746932322412537, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1620558310569398, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5968156915315346, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.360773844877453, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8244054045781316, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.21897388876665771, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.06381683730884546, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8682937796309558, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6862262738337879, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19403199539586746, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0116350851566354, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5184919752831726, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.086471238281698, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.905857886827952, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0969283585975806, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18855889801036763, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6436651084395577, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7495617262936511, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0307026152725487, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.004887497674289748, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.789870654622724, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.035732613995935525, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9541441177355507, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.500201948612159, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13372060659114593, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.23827788365221378, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4124321289654843, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8682937796309558, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2539441033744011, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.33776670698172495, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8225551238465854, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.39854139800815686, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.086471238281698, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.593517468432694, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.29215844708328, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.21897388876665771, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.630640504618321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8893569631420019, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.670912470760237, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0678001268536006, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8224357825447401, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6251959456550721, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8461560219100548, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.943500401069871, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2994201485212902, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.14762058896884464, enabled: true}
  - id: 10095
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
      - {innovation: 0, source: 0, target: 5, weight: 0.07924335422575222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4335951896469792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4502092885236064, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18899661373393717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.506822652079596, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20704034412088565, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.0969830423171802, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.360773844877453, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8093051008496327, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8184851505340816, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.34036556599556655, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8893569631420019, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4085858904014554, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4899020787955468, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.603128591033742, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09964204749296379, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.648301502613128, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.66440064538847, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2948335388018789, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6547746907467303, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.17625940978183072, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8682937796309558, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5640215990194035, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4447325383689502, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.6223281040121975, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.270090352188593, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0235088111149522, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.593517468432694, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8990028662110683, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.21897388876665771, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5337965649182695, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1885194455813575, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.43494451673489587, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5507650776917326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.0200243838814003, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1620558310569398, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8502887147591334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.0648359324639864, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4974729848774571, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7875581839358966, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7673275077263348, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0280591592793926, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.323560586918337, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6630720325406491, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.6412062382400467, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0340299437994018, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5968156915315346, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.678000901825515, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8093051008496327, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.21897388876665771, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 4
    created: 0
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9993
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.07924335422575222, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.8682937796309558, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.323560586918337, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.730302848743102, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -3.1397283868749537, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.1620558310569398, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.5968156915315346, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -4.593517468432694, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.8244054045781316, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.21897388876665771, enabled: true}
champion:
  fitness: 10
  generation: 4
  genome:
    id: 428
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6473787820276038, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.791606963827831, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5856183203687749, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4808895195213585, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.15906749495984193, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.26553158984365766, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7409299516443364, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44063672285092625, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5478076877700753, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1036829069743106, enabled: true}
history:
  - [0, 8.054291726415766, 0.15616503413195326, 0.9670127131179759, 0, 39, 1, 6, 10, 0]
  - [1, 9.741759195869198, 0.41274039202000906, 1.511564803278685, 0, 138, 1, 6, 10, 0]
  - [2, 9.741759195869198, 0.3687434970818218, 1.478198599142162, 0, 200, 1, 6, 10, 0]
  - [3, 9.741759195869198, 0.858466111325479, 1.7582949297542068, 0, 300, 2, 6, 10, 0]
  - [4, 10, 2.203930721570216, 2.595054199760879, 0, 428, 2, 6, 10, 0]
  - [5, 10, 2.330977436209465, 2.474423355897626, 0, 500, 1, 6, 10.01, 0.01]
  - [6, 10, 2.702400195505537, 2.9623762439045236, 0, 600, 1, 6, 10, 0]
  - [7, 10, 2.3719050223654508, 2.4195681240110836, 0, 700, 1, 6, 10, 0]
  - [8, 10, 2.5106959835962344, 2.6390070513046533, 0, 800, 1, 6, 10, 0]
  - [9, 10, 2.079968419902086, 2.4603515899476354, 0, 900, 2, 6, 10.01, 0.01]
  - [10, 10, 1.6107583548382791, 2.1490601505083813, 0, 1000, 2, 6, 10, 0]
  - [11, 10, 2.055148802133008, 2.3615988669030643, 0, 1100, 2, 6, 10, 0]
  - [12, 10, 2.828995967880741, 3.2440427314635247, 0, 1246, 1, 6, 10, 0]
  - [13, 10, 2.4931373843023237, 3.241633726204328, 0, 1300, 1, 6, 10, 0]
  - [14, 10, 2.435956255507526, 3.2514529439012585, 0, 1400, 1, 6, 10.01, 0.01]
  - [15, 10, 3.0695897315958685, 3.468053693185999, 0, 1500, 1, 6, 10, 0]
  - [16, 10, 2.151203019015084, 3.0014275453830486, 0, 1600, 1, 6, 10, 0]
  - [17, 10, 2.1838582657266343, 2.940137144254617, 0, 1700, 1, 6, 10, 0]
  - [18, 10, 2.2595694140169913, 3.1174945159389607, 0, 1800, 1, 6, 10, 0]
  - [19, 10, 2.5567922358795125, 3.249520473434409, 0, 1900, 1, 6, 10, 0]
  - [20, 10, 2.7398973988257684, 3.4721777566367344, 0, 2000, 1, 6, 10, 0]
  - [21, 10, 2.970065433016396, 3.630885382152242, 0, 2100, 1, 6, 10, 0]
  - [22, 10, 2.205330652603542, 3.1144711159998937, 0, 2200, 1, 6, 10, 0]
  - [23, 10, 2.220203729985371, 3.2770692195463726, 0, 2300, 1, 6, 10, 0]
  - [24, 10, 1.9830335262136176, 3.177244501441599, 0, 2400, 1, 6, 10.01, 0.01]
  - [25, 10, 2.887826582409298, 3.4483556976318694, 0, 2500, 1, 6, 10, 0]
  - [26, 10, 3.0871579732057985, 3.6642673507192174, 0, 2600, 1, 6, 10, 0]
  - [27, 10, 2.868932087233884, 3.5070996533825562, 0, 2700, 1, 6, 10, 0]
  - [28, 10, 3.2808504634464284, 3.5861662572491384, 0, 2800, 1, 6, 10, 0]
  - [29, 10, 3.030476613910053, 3.5448027030303613, 0, 2900, 1, 6, 10.01, 0.01]
  - [30, 10, 2.7844882684034773, 3.2002856378840616, 0, 3000, 1, 6, 10.1, 0.07]
  - [31, 10, 2.5482219582678196, 3.284420873807408, 0, 3100, 2, 6, 9.96, 0.01]
  - [32, 10, 3.8072537542240106, 3.4296393404192953, 0, 3200, 2, 6, 9.92, 0]
  - [33, 10, 2.683167722604739, 3.283579539169179, 0, 3300, 2, 6, 9.78, 0]
  - [34, 10, 3.4704778773233924, 3.591652346492323, 0, 3400, 1, 6, 9.72, 0.01]
  - [35, 10, 2.695911590176383, 3.4712128503527335, 0, 3500, 2, 6, 9.77, 0]
  - [36, 10, 2.774574846780406, 3.17082819283343, 0, 3600, 2, 6, 9.81, 0]
  - [37, 10, 2.8320515435232676, 3.320666590640732, 0, 3700, 2, 6, 9.75, 0]
  - [38, 10, 3.360034837275245, 3.6931019633023325, 0, 3800, 2, 6, 9.76, 0]
  - [39, 10, 2.869623604414102, 3.303797087823723, 0, 3900, 2, 6, 9.45, 0]
  - [40, 10, 2.898025636023787, 3.6840868175012607, 0, 4000, 2, 6, 9.32, 0]
  - [41, 10, 3.9487592527708517, 4.187622789048296, 0, 4100, 2, 6, 9.27, 0]
  - [42, 10, 4.373327147890593, 4.35604036815586, 0, 4200, 2, 6, 9.2, 0]
  - [43, 10, 3.8804457676997437, 4.000707269217553, 0, 4300, 2, 6, 9.27, 0]
  - [44, 10, 3.6787163441737336, 3.922437740809758, 0, 4400, 3, 6, 9.52, 0]
  - [45, 10, 3.008647459425835, 3.5002433432498408, 0, 4500, 2, 6, 9.21, 0]
  - [46, 10, 3.270106779257554, 3.822508003731214, 0, 4600, 2, 6, 9.32, 0]
  - [47, 10, 3.7027255622017, 3.9858857260004226, 0, 4700, 2, 6, 9.38, 0]
  - [48, 10, 3.337331666296973, 4.014335402750553, 0, 4800, 4, 6, 9.49, 0]
  - [49, 10, 4.094063534838034, 4.27441445112112, 0, 4900, 2, 6, 9.47, 0]
  - [50, 10, 3.8407710944849796, 4.167272698408936, 0, 5000, 3, 6, 9.61, 0]
  - [51, 10, 3.1439314126720284, 3.6438724198198935, 0, 5100, 3, 6, 9.68, 0]
  - [52, 10, 3.8769304566973775, 4.158268771566145, 0, 5200, 2, 6, 9.89, 0]
  - [53, 10, 3.659919640670871, 4.086550599863212, 0, 5300, 2, 6, 9.78, 0]
  - [54, 10, 4.626017456552196, 4.228058190066527, 0, 5400, 2, 6, 9.39, 0]
  - [55, 10, 4.656326463619855, 4.06531570388487, 0, 5500, 2, 6, 9.21, 0]
  - [56, 10, 4.115443973512186, 4.049784830512424, 0, 5600, 3, 6, 9.36, 0]
  - [57, 10, 3.5544716725995316, 3.791497238023422, 0, 5700, 4, 6, 9.59, 0]
  - [58, 10, 4.375130352703476, 4.018049832786566, 0, 5800, 3, 6, 9.74, 0]
  - [59, 10, 5.431987650719172, 4.237659571475562, 0, 5900, 3, 6, 9.66, 0]
  - [60, 10, 3.638109341410192, 3.852266350779593, 0, 6000, 3, 6, 9.78, 0]
  - [61, 10, 3.577169127207356, 3.994871115516123, 0, 6100, 3, 6, 9.76, 0]
  - [62, 10, 3.38636494038263, 3.9355946227069842, 0, 6200, 4, 6, 9.93, 0]
  - [63, 10, 5.530435634858893, 4.202934187644145, 0, 6300, 3, 6, 9.97, 0]
  - [64, 10, 4.445498058202944, 4.274233021800169, 0, 6400, 3, 6, 9.72, 0]
  - [65, 10, 4.873880626829139, 4.3428635507440525, 0, 6500, 2, 6, 9.98, 0]
  - [66, 10, 5.105474704330315, 4.306470408655446, 0, 6600, 2, 6, 10, 0]
  - [67, 10, 4.494592480677459, 4.360647423847259, 0, 6700, 2, 6, 10, 0]
  - [68, 10, 5.098538618231228, 4.279614661599595, 0, 6800, 2, 6, 10, 0]
  - [69, 10, 5.292278666267514, 4.308561099684501, 0, 6900, 2, 6, 10.01, 0.01]
  - [70, 10, 5.612961283554081, 4.31351704190172, 0, 7000, 2, 6, 10, 0]
  - [71, 10, 3.4403007658329416, 3.9881333810263397, 0, 7100, 3, 6, 10, 0]
  - [72, 10, 4.5928243930125525, 4.451006847222418, 0, 7200, 2, 6, 10, 0]
  - [73, 10, 4.704360518266625, 4.4709015978651765, 0, 7300, 2, 6, 10, 0]
  - [74, 10, 4.310930231953939, 4.190847143250674, 0, 7400, 2, 6, 10, 0]
  - [75, 10, 4.560127564086975, 4.5372819769974155, 0, 7500, 2, 6, 10, 0]
  - [76, 10, 5.6102056060172, 4.358773447991499, 0, 7600, 2, 6, 10, 0]
  - [77, 10, 5.347655021935033, 4.2419550154379655, 0, 7700, 2, 6, 10, 0]
  - [78, 10, 5.112675470227199, 4.519622463136604, 0, 7800, 2, 6, 10, 0]
  - [79, 10, 4.336542655687076, 4.539430219320338, 0, 7900, 2, 6, 10.01, 0.01]
  - [80, 10, 4.866135713671808, 4.647620443833752, 0, 8000, 1, 6, 10, 0]
  - [81, 10, 4.413819074662325, 4.437897164632043, 0, 8100, 1, 6, 10.01, 0.01]
  - [82, 10, 4.334651306836071, 4.635493703223572, 0, 8200, 1, 6, 10, 0]
  - [83, 10, 4.227459692880314, 4.5744368750116555, 0, 8300, 1, 6, 10, 0]
  - [84, 10, 3.171522684590987, 4.178878847014497, 0, 8400, 1, 6, 10, 0]
  - [85, 10, 4.383687211774902, 4.709046582608876, 0, 8500, 1, 6, 10, 0]
  - [86, 10, 5.231775661157034, 4.651450212495103, 0, 8600, 1, 6, 10, 0]
  - [87, 10, 5.670494956508866, 4.323153743270821, 0, 8700, 1, 6, 10, 0]
  - [88, 10, 5.663753218612694, 4.441147859880913, 0, 8800, 2, 6, 10, 0]
  - [89, 10, 3.7506191467307826, 4.267351843864368, 0, 8900, 2, 6, 10, 0]
  - [90, 10, 3.8827358542251864, 4.575703941418704, 0, 9000, 1, 6, 10, 0]
  - [91, 10, 5.59000736924014, 4.654563543023208, 0, 9100, 1, 6, 10, 0]
  - [92, 10, 4.997550488631362, 4.569259644782123, 0, 9200, 1, 6, 10, 0]
  - [93, 10, 5.081301606695791, 4.64963744869346, 0, 9300, 2, 6, 10, 0]
  - [94, 10, 5.992498867188467, 4.557921692522922, 0, 9400, 1, 6, 10, 0]
  - [95, 10, 5.133382723842931, 4.478022412016806, 0, 9500, 1, 6, 10, 0]
  - [96, 10, 4.537813676053287, 4.475709130704088, 0, 9600, 2, 6, 10, 0]
  - [97, 10, 4.541134607066587, 4.626599479283638, 0, 9700, 1, 6, 10, 0]
  - [98, 10, 4.570284758682475, 4.689058481835694, 0, 9800, 1, 6, 10, 0]
  - [99, 10, 4.766657748798234, 4.472487567787975, 0, 9900, 1, 6, 10, 0]
# checksum 914eacfc187cc3ac
