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

rng: 14765968581067017126 462281389888222870 17821234438307284481 16104931264744122183 17262698811989335750 17007470791901697783 10917836108993102392 11742121694560543281 383611081139746079 7868250413846984641 14593437605597352981 4266582202175351074 14661986382593938893 598463036136473873 743994192044382562 14364376450864396003 13778684476400336829 15679331883267558648 17200166533414275597 7538394222874639512 12758404159089288866 10357717018201253718 14912840218359111639 8161935558483042521 9769494308478378536 13195518417093869510 12702710495972293622 8711025105936845201 205793014680128944 4847699208340385806 8870547256884357097 12895059778438715286 14668410420041619140 8390878211034374234 9356791408656924308 17531113378916812914 11552956709805366836 1493278705057716916 8791879953208872558 16252903432233356606 8041170805876254651 5121187057861355003 7483569551063078681 2167983762872949786 16348670820140419332 2143767887823975496 6428884541880110498 325900942854213511 18166826844428685007 7987177647503942940 10641373277726377974 7873157718749973424 12007789352527692236 12083575061118065255 10000725804236749962 13135342452018240883 15377385528717971712 17014408099097757059 17302580766226389477 10619521763180070625 815399487880838985 12404150491184689709 15775701042794490198 5783789760948580929 2257025684546984450 10984296130014152709 5312951869689746594 5514474609114175824 10282578078329109071 17132278002333956827 2492898309366969770 5958763928901698834 16538947067194290259 11561035560641411680 2770608696129400539 15188781432626436624 17897419195276031839 8420459788331545678 12543353528228695629 7369225803074898471 16371946129607069411 16891776457846230743 9191048360852098445 14559005262651134418 7852063093420570172 12407550109282464170 9424790223969732203 8173961239761910810 10355602629349137577 12071244643424742744 14567989304777418166 17549160649306386320 3226891379326533801 4629940923199117703 1037315338554915709 7405235244063329575 2210567748523249286 14739550113599426780 12193563222952345741 1050080297984544868 1172987306704615866 519647887464738900 14930828152797580214 14524825664772414289 12115553403288130408 3067452355224691865 8499654458823755018 15269311951294855845 6612994586430504111 17350652384600349662 1167041668074582842 5495823124366777408 3758032099523842810 9068260416761210660 7682569024811206715 9465340558962377895 15771052887084032326 6904627452758203026 15821282436165112414 3951180786481879049 5521956328847222619 9833833760895025904 7411574063105335095 6425600365835941911 2701839521493007152 1629212021604680563 10639067580975647072 17286459860351576019 7287803143488548311 14677188314834736759 4052308263353729644 13122892881857890363 12286011004445752970 8703779399379219622 645309560845042570 10238223062891113963 16263538156358655302 12918296826485709294 17370126255778374823 7698383396240892209 9326067271766211753 5861630248586191051 17821624865314735386 568761606892563581 1664342343018901337 319804809288480941 13045760951140066958 3402305764209202192 15269753420040068983 8064858986602152788 14004439709495747448 9514048275514140729 9394833501929768742 9575696219419431858 9496620020248092082 17842418624822646741 16830811073732891761 8912426365518749763 13555942207104545405 10983242471664225444 15735896932448877136 9041665526040027244 1615597864072255619 15325440161139903880 6774251536847293806 8646691508237457426 6136128287624803839 12747538103920666759 6614060475855273968 1251530030477800266 18062439223661017339 59835822168651483 11487282684482569998 1232075543856233141 17347899897997692450 215232881096438018 1081837483725786966 11680616964373313009 7352663716123403977 12496059452515953279 5341492118792923427 7761553043049322881 7514589652591963757 17158491299298547803 13300442061933517049 12831913842667405331 10728681844618994536 309078743862587665 13505011181844280434 448237377192611414 3112901586605607352 15572125785707560112 11024845208871985900 16544950668908215678 4456328692615630478 2583132558252734802 11275268889980650366 18308419238254327227 13480904794587580916 16267599411917685522 2680618101071858236 17393119573029847020 7597092335429247212 5568602533343780423 2270277445348709647 8383230501528473697 14180325357142735941 676094179020821971 16756905162885510065 14097329063605365614 9007123758748638455 16882574636385981713 4454249250287038840 17384806128680449560 12013358024796289251 314201524523568500 11345505760497492177 14867609563232584966 4312333406761534838 1654727492183149503 8066072240968507570 9814105866462061976 1765618673423200332 5446645587479745623 9548401981907683322 5041679664389745451 11981446352849455007 16164589050621587882 17263915438015727358 3802066687083089791 8729646861554811887 9277873391934534256 3669275454215586424 14806205508984630396 16261400893855688724 14292417536741301298 2349112863532505731 15841601146580881433 3440758743451719664 7095819891651624019 15897844536695926111 351980534169918277 1395388911616699202 15812589039149277505 11501590041555771738 8540553399665718377 5927090878665250587 13640026275828363564 5972977525844895018 16950192464980044468 5976710098794841825 8662850728942079233 17065518059952703726 14415205888590493832 360549746596156746 14868704069958994011 13517400309256467009 15164662911404885010 4997314369798764002 10752962811443335645 67093080649741556 6174290520344831211 18224339981544044142 3447528819559536278 4632957781882870356 13842055421429062713 1887991534276662756 8184259777126474699 11519399112446438291 15342694379636059909 9063422365366955453 10819298731665794677 6581237193014311824 2638099778803069540 15025844304864163988 9135401747248435468 18318945888644928598 2123886558219414998 15210394867357213035 2313235561317019857 10609820715776422806 4208410993575976366 2188747695986182265 12850430910698661329 1698906293549519769 13595025998939862456 7365015840854243948 15759447216913308378 11003732606600818004 12986607661300499461 12919180127895213037 14206013449327599619 8530867200055563306 8998266416389910297 5421755922760137529 4434284570547514870 14027358855361276202 5670868763412119682 14905560162800089129 5111767028831901287 6422143201368216805 9655848987272000042 12779972887966838777 17539082598049143312 13165187822251525648 8455340281290877506 562717549942658136 5478490449164556086 375535706192697389 7408018703272978455 664569301870621341 9358427894198833670 102
next_genome_id: 10000
next_species_id: 15
threshold: 6
innovations:
  next_node: 9
  next_innovation: 14
  connections: [[0, 5, 0], [0, 6, 5], [0, 8, 12], [1, 5, 1], [1, 6, 6], [2, 5, 2], [2, 6, 7], [2, 7, 10], [3, 5, 3], [3, 6, 8], [4, 5, 4], [4, 6, 9], [7, 5, 11], [8, 6, 13]]
  splits: [[0, 6, 8], [2, 5, 7]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9826033782365511, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6148857290569921, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.049779855089801706, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4280404730386034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0845300706297053, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.27296174397936723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6514528299336692, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4458740085414075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1983267460188232, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1715195010273964, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0977290785818483, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9592258587472682, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.096673780465265, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4280404730386034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04250751125874658, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.721969839470125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6514528299336692, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1747975145948866, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.41375371502122943, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4590321048669486, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9826033782365511, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6148857290569921, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.149107458558785, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3623981705025308, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0845300706297053, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.27296174397936723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6514528299336692, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48566603896467575, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1983267460188232, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1715195010273964, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7540024401148413, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.047762051959448, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.589276287098484, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7391241649625633, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.13079706763820434, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.27296174397936723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.47639699642232214, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5265743779155523, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.110322568452654, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.738314231872721, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7540024401148413, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6184730233479854, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1823199405853355, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1090125303625986, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.22011782548802655, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8486117058974632, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.783317137913194, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3867869598553924, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.03151882305690894, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.8648819213594283, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7540024401148413, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6761576362897747, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1823199405853355, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1090125303625986, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0845300706297053, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.27296174397936723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4651231956865726, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4847007283429412, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08844626614307341, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.538876006057095, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1280294728384872, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1956369409587277, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7639830311777986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1012112689031939, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11977089955216884, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6013924267727534, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6514528299336692, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3510935969423086, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9267905615135378, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.76337272857552, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9826033782365511, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.10983217729278272, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1406946742838358, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4280404730386034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.00508496135107786, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.721969839470125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6514528299336692, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1626228026961256, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.469044569234817, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7236844143986738, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3647014525928454, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6299124498233926, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0859886333667141, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7391241649625633, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.17938253220806183, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.922556710904074, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0522513701612326, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7325231044038591, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8176335764326952, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4590321048669486, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9326453714559753, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5062021420357078, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.19995196105607616, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8857983533013096, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7546282672731142, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8720979346983423, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8288491414282712, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6990648816171117, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.605181959100848, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.4725465457870905, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0977290785818483, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6148857290569921, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7639830311777986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4280404730386034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0845300706297053, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9888142002984386, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6514528299336692, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3795936983177537, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9267905615135378, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9137294411393921, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.09830213955398, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.10983217729278272, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1683486946884991, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4958985955225881, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08399292049785619, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8486117058974632, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4736721833620078, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5671854221747483, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9267905615135378, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9129601384440991, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5725859082450304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6299124498233926, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5123617158697182, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.9627671486395464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8968242956916219, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9202977600119736, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7063246583406443, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8442258909058061, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.31217494914233734, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9137294411393921, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7540024401148413, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.55859356213432, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.589276287098484, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8857983533013096, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3462609294680554, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.091484105110369, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6514528299336692, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6804921227820644, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9842093583935119, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1715195010273964, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4492492408132436, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6148857290569921, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0721694640204193, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7391241649625633, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.509691253299862, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2442657235355479, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2482449647822573, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.176239567778834, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1983267460188232, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.3713916806800395, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9504724727497661, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6148857290569921, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7711142333424923, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9421352083611448, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.37641067858750316, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2442657235355479, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8663982734289747, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.418996529039036, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2140220441227209, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.156397356591242, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7540024401148413, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.21138492413819776, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.500517973686657, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8851451503100614, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19578578098210814, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.609489072645722, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3054020283928858, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.885685475431502, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3884497835017418, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.9993280709009067, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5725859082450304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6299124498233926, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5697524073637208, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.059966827494237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3507910981599979, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.046948367165084104, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.43206926684434, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4847007283429412, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07620562473684717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9137294411393921, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5877753734417934, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6299124498233926, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.087011051272982, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.059966827494237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4619724941183406, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4463152468312764, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.43206926684434, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4847007283429412, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23183085624699834, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7986908318724768, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9826033782365511, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6148857290569921, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4060885081213851, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.6517316071791757, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0845300706297053, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.49878694640784604, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3844009890874861, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4458740085414075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8709093552877313, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.395465271738133, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1931563809782177, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.55859356213432, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.589276287098484, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4280404730386034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08399292049785619, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8486117058974632, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.783317137913194, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3149472737149623, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8135081278058218, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.76337272857552, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7540024401148413, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5653244777911731, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8785913612058398, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.326353730150573, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.13079706763820434, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4842593003043659, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5211205425053861, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3301449062532522, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.061412663422554026, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6453816280596105, enabled: true}
  - id: 9922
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
      - {innovation: 0, source: 0, target: 5, weight: -1.4790133370892882, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6299124498233926, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.45805801790104406, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7391241649625633, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.13079706763820434, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9151115176032688, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6514528299336692, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.04976757960765055, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9455945333661468, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6453816280596105, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1482971974286906, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.0794548286782204, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0721694640204193, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7391241649625633, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.39576527445162163, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2442657235355479, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0522513701612326, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.669795023942564, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1983267460188232, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.3713916806800395, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9826033782365511, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.55859356213432, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.589276287098484, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8551624273663225, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.00508496135107786, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7761626394042882, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8663982734289747, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6990648816171117, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8962341113063803, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1715195010273964, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8194372078457197, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.10983217729278272, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1406946742838358, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4280404730386034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.00508496135107786, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.721969839470125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.824165412941876, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2917536111969157, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7921430448292346, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7236844143986738, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3892049653397789, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6299124498233926, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5123617158697182, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.059966827494237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0845300706297053, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8113965851907352, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7460376509271511, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4847007283429412, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.28183158538345143, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9137294411393921, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.343598417831398, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6148857290569921, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.049779855089801706, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4280404730386034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6901112187417037, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.27296174397936723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6514528299336692, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.833371235613601, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9267905615135378, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2677613866267383, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1280294728384872, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6148857290569921, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3968399960314155, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4280404730386034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0845300706297053, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2131735852940786, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6514528299336692, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3510935969423086, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.906857546085213, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1677045765895662, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2633859634371114, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.55859356213432, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6607863741624359, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8707198998345147, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1390782937247737, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8673126830961371, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6135417546552486, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4847007283429412, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9601050455299669, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8121737887564946, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.395271161206336, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3217717520526344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.021764976248901, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.1070871410115735, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08399292049785619, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5341970063830322, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0522513701612326, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2426110169883744, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07620562473684717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4590321048669486, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9826033782365511, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4769330521085329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7233954671918941, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.059966827494237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08399292049785619, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5341970063830322, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6514528299336692, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.669795023942564, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1983267460188232, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.8496947296484776, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7540024401148413, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6148857290569921, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5224594416454369, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2140456224043303, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.13079706763820434, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5916056640044504, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6514528299336692, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8173646551889967, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1508236554583966, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6453816280596105, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1280294728384872, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6148857290569921, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7639830311777986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4280404730386034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0845300706297053, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4093807154066216, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6514528299336692, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3510935969423086, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9267905615135378, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9137294411393921, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9504724727497661, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.10889060796791483, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6798035478462988, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8019930840916227, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.15806175930220878, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3995932311463468, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0522513701612326, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.816611420741579, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2140220441227209, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4590321048669486, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7779071969524629, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4988387929273264, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.05976365447411913, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.396925919449971, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7800750769770212, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6409946963193449, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0522513701612326, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.669795023942564, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4623410275267696, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.9688032419574215, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1482971974286906, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4769330521085329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5123617158697182, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.059966827494237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08399292049785619, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5341970063830322, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0522513701612326, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.669795023942564, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.385406353255496, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4590321048669486, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9504724727497661, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.24974131074041178, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7711142333424923, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8019930840916227, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.11674955372037694, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3995932311463468, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6514528299336692, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.418996529039036, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2140220441227209, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.156397356591242, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7540024401148413, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6184730233479854, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.258778740462917, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1090125303625986, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.52657319959255, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.27296174397936723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4651231956865726, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4847007283429412, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08844626614307341, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.538876006057095, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8041474323531577, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4769330521085329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.049779855089801706, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.059966827494237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08399292049785619, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.45331467870329323, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6514528299336692, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.528417876797598, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.180794938297666, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1715195010273964, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6242590753686649, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1293875724991358, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5123617158697182, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4958985955225881, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08399292049785619, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5341970063830322, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3978673916001453, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0875077247438332, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9267905615135378, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.395465271738133, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3647014525928454, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.20131305481293021, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0859886333667141, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.33761000851833056, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2336812482335393, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.27296174397936723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4651231956865726, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4847007283429412, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08844626614307341, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.538876006057095, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6169450988583263, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.242467838677432, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1683486946884991, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.059966827494237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08399292049785619, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5341970063830322, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5271677031588815, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.669795023942564, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3536921236704945, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4590321048669486, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7779071969524629, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6299124498233926, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.13805931655236586, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.217248193284978, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.12974543514032533, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6409946963193449, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6514528299336692, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6845231558248421, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07620562473684717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.833749524256832, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1482971974286906, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9653056399130895, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0721694640204193, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.679556106650637, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1390782937247737, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8296276719771145, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.52075378590755, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7148192954542965, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.539235882186047, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.071117293218975, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9340420112942702, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.21138492413819776, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1683486946884991, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.607788955569622, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08399292049785619, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8486117058974632, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6514528299336692, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9331057821667768, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3536921236704945, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4590321048669486, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8163408988080665, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.047762051959448, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1683486946884991, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.023951402841695335, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.22948623561742038, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.571961602119267, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3844009890874861, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9331057821667768, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9267905615135378, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6788564900398031, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0977290785818483, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.10368536575370596, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.500517973686657, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9927326571854385, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08399292049785619, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.313118791392057, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.853602058913368, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1747975145948866, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8613417794956142, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1364926588682085, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8042704359407749, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9592258587472682, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1491785917422357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9927326571854385, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04250751125874658, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0004643093600145, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.853602058913368, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1747975145948866, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.41375371502122943, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4590321048669486, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6242590753686649, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1293875724991358, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1683486946884991, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.29811081731551736, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11286298449133658, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0008855310446196, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3978673916001453, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9331057821667768, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6319628994749269, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.395465271738133, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8042704359407749, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6248360462390226, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5022335435026966, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.4171582233853393, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.12974543514032533, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8486117058974632, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6514528299336692, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6845231558248421, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07620562473684717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.9993280709009067, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8729041221756217, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6148857290569921, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1683486946884991, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4111862462400795, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21523017087734675, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0046475590480428, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6514528299336692, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9331057821667768, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.315196308828255, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.395465271738133, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9504724727497661, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.21138492413819776, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7711142333424923, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1519791581631313, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3262664391337313, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3995932311463468, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6514528299336692, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.418996529039036, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5686891245276713, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.156397356591242, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0977290785818483, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9592258587472682, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.500517973686657, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3263223577160765, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7142679139658583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.313118791392057, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7452659104126937, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7950392723458579, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3800149427041597, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4590321048669486, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9826033782365511, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.10983217729278272, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1406946742838358, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.109822440155509, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.17938253220806183, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.313118791392057, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0522513701612326, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8750552552016697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.17653165239452592, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7236844143986738, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0977290785818483, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2389807419747238, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.393420308476397, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4280404730386034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11826653457052055, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9361432566262577, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6514528299336692, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3733272651651867, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08844626614307341, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4590321048669486, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.22548572548707946, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.55859356213432, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0721694640204193, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9943546808424366, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1390782937247737, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2442657235355479, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8663982734289747, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7148192954542965, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.889188229537396, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.3713916806800395, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2383750988909425, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6148857290569921, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.931083573535933, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.059966827494237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0845300706297053, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9888142002984386, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6514528299336692, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3510935969423086, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9267905615135378, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4590321048669486, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1482971974286906, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2720245739098455, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5123617158697182, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8013180218910416, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08399292049785619, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5341970063830322, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0522513701612326, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.669795023942564, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07620562473684717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4590321048669486, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6242590753686649, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3521895968103684, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.681458525041386, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4958985955225881, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.11674955372037694, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0008855310446196, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16433375588135482, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9331057821667768, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.49280488052770455, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.395465271738133, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0977290785818483, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1856269791823726, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.500517973686657, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7149544211649288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08399292049785619, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.313118791392057, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.853602058913368, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.669795023942564, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07620562473684717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4590321048669486, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8729041221756217, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2474753355559631, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0073522647587019, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4958985955225881, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.12022887376127353, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9888142002984386, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3844009890874861, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.982904724005265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3463347048864589, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6573932193873016, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9340420112942702, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6299124498233926, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2233346887824883, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7391241649625633, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18166206515403008, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0046475590480428, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4263931671571055, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9331057821667768, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5024100905799092, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7954959381544544, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7540024401148413, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.628160110304543, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.589276287098484, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7391241649625633, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0845300706297053, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.914394079180597, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6514528299336692, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1933349198487158, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07620562473684717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6453816280596105, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4352882870697977, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1293875724991358, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0721694640204193, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.679556106650637, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1390782937247737, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8673126830961371, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3978673916001453, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7148192954542965, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.539235882186047, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.071117293218975, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7540024401148413, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.047762051959448, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1683486946884991, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4958985955225881, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4452849076637118, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0046475590480428, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3844009890874861, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6412577707520639, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8176335764326952, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8792170970132451, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8042704359407749, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.21138492413819776, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7711142333424923, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9392410429882287, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08399292049785619, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8486117058974632, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6514528299336692, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.418996529039036, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0102269647368456, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.2585683536566132, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4332913351292438, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6299124498233926, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5022335435026966, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.217248193284978, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.12974543514032533, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1394390068315894, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6514528299336692, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9331057821667768, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07620562473684717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.9993280709009067, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0977290785818483, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4634960869317102, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0067218730655005, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6177392923934617, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.630343259299307, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9748258680590978, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1217788701501543, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1747975145948866, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.41375371502122943, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7245911026418383, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9826033782365511, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.55859356213432, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.589276287098484, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8857983533013096, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.00508496135107786, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8720979346983423, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8663982734289747, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6990648816171117, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.605181959100848, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1715195010273964, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0977290785818483, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8095824752643096, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5022335435026966, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.330198263693757, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.13687509215340535, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6409946963193449, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6514528299336692, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1747975145948866, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07620562473684717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4590321048669486, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9826033782365511, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6148857290569921, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7347259981408274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4280404730386034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6819226085238537, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.27296174397936723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6514528299336692, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.03092305815488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1983267460188232, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.388667316526962, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.09830213955398, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6077651443979576, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.21671851177390405, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4280404730386034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.17938253220806183, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.313118791392057, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3485862159928683, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8750552552016697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.03949586414842437, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.76337272857552, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9340420112942702, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6184730233479854, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1823199405853355, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7958083265348574, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0845300706297053, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.032970901472262, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4651231956865726, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4847007283429412, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08844626614307341, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4590321048669486, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.551240855496822, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8923668514122225, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.589276287098484, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4958985955225881, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.13085182401990886, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8486117058974632, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9933604738433975, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9331057821667768, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.021449443155844072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.395465271738133, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7540024401148413, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5653244777911731, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.589276287098484, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7391241649625633, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.42968225923540937, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.27296174397936723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6514528299336692, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3158705870660983, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8176335764326952, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6453816280596105, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7299794521460213, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6299124498233926, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.589276287098484, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4589452345966243, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.13079706763820434, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.27296174397936723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3119977446801166, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7325231044038591, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8176335764326952, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4590321048669486, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7540024401148413, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5653244777911731, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7711142333424923, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7391241649625633, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9286310517007939, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.27296174397936723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6514528299336692, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8173646551889967, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2140220441227209, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.156397356591242, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6242590753686649, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1293875724991358, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6798074651938231, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4958985955225881, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6739973660503289, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0008855310446196, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4651231956865726, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4847007283429412, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9905527381439156, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.395465271738133, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9826033782365511, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.55859356213432, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.589276287098484, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8857983533013096, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.00508496135107786, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8720979346983423, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8663982734289747, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6990648816171117, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.605181959100848, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1715195010273964, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2633859634371114, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.55859356213432, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1683486946884991, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.679556106650637, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3500653956238624, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0008855310446196, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6035814009041809, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9331057821667768, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.167882371642523, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.071117293218975, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7540024401148413, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.10983217729278272, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1823199405853355, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4491562906479794, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08399292049785619, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8486117058974632, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1779395482719395, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6191203455440666, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.508840982356956, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.633133966930706, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0977290785818483, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3521895968103684, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.681458525041386, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7564660303071118, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.17938253220806183, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.313118791392057, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8476428157336642, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8750552552016697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08844626614307341, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4590321048669486, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7540024401148413, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6148857290569921, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.049779855089801706, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7391241649625633, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.48231330137172135, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.27296174397936723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5803896811388846, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6950123905296743, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1983267460188232, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1715195010273964, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7251257510376785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.55859356213432, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5888155831997504, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7564660303071118, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1546877845783331, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4732131779688793, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2660411952620185, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7148192954542965, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.539235882186047, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4590321048669486, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6465013835979838, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.21138492413819776, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8854780237652853, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1824512045632556, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.39576527445162163, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4169552598289212, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5249478864449865, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1747975145948866, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0102269647368456, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.3713916806800395, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5725859082450304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6299124498233926, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5123617158697182, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.059966827494237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0845300706297053, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.914394079180597, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6587903351277979, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4847007283429412, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7107689913838093, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9137294411393921, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2633859634371114, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09598065684956958, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0721694640204193, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.307207144956889, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1390782937247737, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8673126830961371, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.601532413317658, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7148192954542965, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.539235882186047, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.071117293218975, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2633859634371114, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.21138492413819776, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0721694640204193, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9927326571854385, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2555816264617944, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8486117058974632, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6514528299336692, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.101187002434475, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.539235882186047, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.9993280709009067, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7540024401148413, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.10983217729278272, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1823199405853355, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4280404730386034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24999565958158593, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8486117058974632, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4651231956865726, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4847007283429412, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.021449443155844072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.538876006057095, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1482971974286906, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4769330521085329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5123617158697182, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.059966827494237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.16025158065041484, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5341970063830322, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9894993655182347, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.1884886644732813, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07620562473684717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4590321048669486, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9504724727497661, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.21138492413819776, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1823199405853355, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9000708165277134, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0845300706297053, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3995932311463468, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6514528299336692, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8383163281825088, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5822632593789907, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5805119144699864, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7540024401148413, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4769330521085329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.589276287098484, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.059966827494237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.13079706763820434, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5466708196736353, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0522513701612326, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.669795023942564, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07620562473684717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4590321048669486, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.09830213955398, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.10983217729278272, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.681458525041386, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7564660303071118, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.17736503290241956, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.36143857742580976, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.783317137913194, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5671854221747483, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3281927109792102, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4590321048669486, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0977290785818483, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3521895968103684, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.681458525041386, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7564660303071118, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.17938253220806183, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.313118791392057, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0522513701612326, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8750552552016697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08844626614307341, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4590321048669486, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9826033782365511, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6148857290569921, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.681458525041386, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4280404730386034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0845300706297053, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.313118791392057, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0522513701612326, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4458740085414075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1983267460188232, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1715195010273964, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.09830213955398, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.10983217729278272, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5573892523078794, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4280404730386034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08399292049785619, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.721969839470125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6514528299336692, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9962890795948958, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1378483160429338, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7236844143986738, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4492492408132436, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1293875724991358, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0721694640204193, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.164780732596281, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.11674955372037694, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3382709844026182, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3978673916001453, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.566485815147623, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1983267460188232, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.3713916806800395, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6749535189024466, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.11653209009693666, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.500517973686657, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6177392923934617, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8519856216230308, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6409946963193449, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6150982789005474, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6845231558248421, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07620562473684717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.452802010398695, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7779071969524629, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2657049277250003, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1683486946884991, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4958985955225881, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.12974543514032533, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6409946963193449, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3844009890874861, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9331057821667768, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9267905615135378, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.9993280709009067, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 18
    created: 0
    members: [9900, 9901, 9902, 9903, 9904, 9905, 9906, 9907, 9908, 9909, 9910, 9911, 9912, 9913, 9914, 9915, 9916, 9917, 9918, 9919, 9920, 9921, 9922, 9923, 9924, 9925, 9926, 9927, 9928, 9929, 9930, 9931, 9932, 9933, 9934, 9935, 9936, 9937, 9938, 9939, 9940, 9941, 9942, 9943, 9944, 9945, 9946, 9947, 9948, 9949, 9950, 9951, 9952, 9953, 9954, 9955, 9956, 9957, 9958, 9959, 9960, 9961, 9962, 9963, 9964, 9965, 9966, 9967, 9968, 9969, 9970, 9971, 9972, 9973, 9974, 9975, 9976, 9977, 9978, 9979, 9980, 9981, 9982, 9983, 9984, 9985, 9986, 9987, 9988, 9989, 9990, 9991, 9992, 9993, 9994, 9995, 9996, 9997, 9998, 9999]
    representative:
      id: 9875
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.1052722679877096, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.013725021505995194, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.41667260302245, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.9927326571854385, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.08399292049785619, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.1426257589079802, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.9008225703269349, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.0978907713229402, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.2140220441227209, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.27863095100825275, enabled: true}
champion:
  fitness: 10
  generation: 18
  genome:
    id: 1879
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9826033782365511, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.05705772161228395, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2820656603601203, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1136462128130615, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0845300706297053, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3462336647621744, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6976063032714553, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7260799905230972, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1983267460188232, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.3533838319853926, enabled: true}
history:
  - [0, 3.4685033308253295, 0.03560931291247764, 0.34507506989546105, 0, 44, 1, 6, 10, 0]
  - [1, 3.4685033308253295, 0.061563874383435344, 0.3837935269655556, 0, 100, 1, 6, 10, 0]
  - [2, 3.4685033308253295, 0.05298407623145038, 0.3681892861876139, 0, 200, 1, 6, 10, 0]
  - [3, 3.4685033308253295, 0.03469662910374097, 0.3451105692371392, 0, 300, 1, 6, 10, 0]
  - [4, 5.375054784696004, 0.09339675170360348, 0.6338994038760402, 0, 486, 1, 6, 10, 0]
  - [5, 9.98928949435278, 0.17489312193449133, 1.1401840846448286, 0, 581, 1, 6, 10, 0]
  - [6, 9.98928949435278, 0.12117192755454159, 0.9973389035146819, 0, 600, 1, 6, 10, 0]
  - [7, 9.98928949435278, 0.12154376223956014, 0.9991522020865097, 0, 700, 1, 6, 10, 0]
  - [8, 9.98928949435278, 0.15276984590561904, 1.0517962277640696, 0, 800, 1, 6, 10, 0]
  - [9, 9.98928949435278, 0.2615139343015186, 1.3129303601330122, 0, 900, 1, 6, 10, 0]
  - [10, 9.98928949435278, 0.27997646206934396, 1.2609513015188047, 0, 1000, 1, 6, 10, 0]
  - [11, 9.98928949435278, 0.2063275312434808, 1.0834278782996012, 0, 1100, 1, 6, 10, 0]
  - [12, 9.98928949435278, 0.34257599136866274, 1.4020984259463496, 0, 1200, 1, 6, 10, 0]
  - [13, 9.98928949435278, 0.3899596054012537, 1.5864879822648796, 0, 1300, 1, 6, 10, 0]
  - [14, 9.98928949435278, 0.19670609354550767, 1.0814883370404953, 0, 1400, 1, 6, 10, 0]
  - [15, 9.98928949435278, 0.4205271268341808, 1.6480088596949491, 0, 1500, 1, 6, 10, 0]
  - [16, 9.98928949435278, 0.4352377270937095, 1.5266385775441047, 0, 1600, 1, 6, 10, 0]
  - [17, 9.98928949435278, 0.48658244877072343, 1.596280227878021, 0, 1700, 1, 6, 10, 0]
  - [18, 10, 0.42662096973504116, 1.7006068176414584, 0, 1879, 1, 6, 10, 0]
  - [19, 10, 0.33512433012109105, 1.3409188924963649, 0, 1900, 1, 6, 10, 0]
  - [20, 10, 0.5795470564971377, 1.5084778333915083, 0, 2000, 1, 6, 10, 0]
  - [21, 10, 0.47033629464604876, 1.7917221339781109, 0, 2100, 1, 6, 10, 0]
  - [22, 10, 0.5861314309815835, 1.6894682074501388, 0, 2200, 1, 6, 10.01, 0.01]
  - [23, 10, 0.7104771492780482, 1.8974245893369424, 0, 2300, 1, 6, 10, 0]
  - [24, 10, 0.6237778589369499, 1.6611094253636285, 0, 2400, 1, 6, 10, 0]
  - [25, 10, 0.8714310439228289, 2.186127922310923, 0, 2500, 1, 6, 10, 0]
  - [26, 10, 0.8871946624123253, 2.0507024920542167, 0, 2600, 1, 6, 10, 0]
  - [27, 10, 0.6361767826495502, 1.5991908908590997, 0, 2700, 1, 6, 10, 0]
  - [28, 10, 0.7132261698985175, 1.8958602628167822, 0, 2800, 1, 6, 10, 0]
  - [29, 10, 0.7760738894386666, 2.0309238611842613, 0, 2900, 1, 6, 10, 0]
  - [30, 10, 0.4270169242887637, 1.3870261846252996, 0, 3000, 1, 6, 10, 0]
  - [31, 10, 0.7735704446864712, 2.0489232419957095, 0, 3100, 1, 6, 10, 0]
  - [32, 10, 0.9252399375729428, 2.2256730900932507, 0, 3200, 1, 6, 10, 0]
  - [33, 10, 0.6509430702266802, 1.971672945441443, 0, 3300, 1, 6, 10, 0]
  - [34, 10, 0.8572481075768372, 2.2136945994326798, 0, 3400, 1, 6, 10, 0]
  - [35, 10, 0.9035363047502329, 2.096251607416382, 0, 3500, 1, 6, 10, 0]
  - [36, 10, 1.440076921552076, 2.5066927693913184, 0, 3600, 1, 6, 10, 0]
  - [37, 10, 1.124171931860581, 2.687938376804147, 0, 3700, 1, 6, 10, 0]
  - [38, 10, 0.809406291368703, 1.8890322026150668, 0, 3800, 1, 6, 10, 0]
  - [39, 10, 0.9014597346597334, 2.073914175986073, 0, 3900, 1, 6, 10, 0]
  - [40, 10, 1.003557448162109, 2.3561552291313483, 0, 4000, 1, 6, 10, 0]
  - [41, 10, 1.1614957211103658, 2.4508203055462454, 0, 4100, 1, 6, 10, 0]
  - [42, 10, 0.6448537724468373, 1.676230816805564, 0, 4200, 1, 6, 10, 0]
  - [43, 10, 1.1727560972885576, 2.599581578680336, 0, 4300, 1, 6, 10, 0]
  - [44, 10, 1.2130621279646343, 2.4968039125840944, 0, 4400, 2, 6, 10, 0]
  - [45, 10, 0.8966614547790378, 1.9119928892971403, 0, 4500, 1, 6, 10, 0]
  - [46, 10, 1.1743291682811197, 2.2715982620609436, 0, 4600, 1, 6, 10, 0]
  - [47, 10, 1.2629143182015306, 2.5246270923605283, 0, 4700, 1, 6, 10, 0]
  - [48, 10, 1.0489306867600598, 2.5417897743956996, 0, 4800, 1, 6, 10, 0]
  - [49, 10, 1.1322142314444574, 2.3670364297049433, 0, 4900, 2, 6, 10, 0]
  - [50, 10, 1.6135689501260995, 2.73048573433816, 0, 5000, 1, 6, 10, 0]
  - [51, 10, 1.327518122556247, 2.5581446086189095, 0, 5100, 2, 6, 10, 0]
  - [52, 10, 1.5014313032574154, 3.1084037421148443, 0, 5200, 1, 6, 10, 0]
  - [53, 10, 1.3399191303392117, 2.715742987806264, 0, 5300, 1, 6, 10, 0]
  - [54, 10, 1.0670073633971153, 2.372372654603434, 0, 5400, 3, 6, 10, 0]
  - [55, 10, 0.8933653939745676, 2.0952255286315946, 0, 5500, 1, 6, 10, 0]
  - [56, 10, 1.091091617059638, 2.5035315577964226, 0, 5600, 1, 6, 10, 0]
  - [57, 10, 1.0906032188822956, 2.2078434072568287, 0, 5700, 1, 6, 10, 0]
  - [58, 10, 1.2372227018660011, 2.499296496537949, 0, 5800, 1, 6, 10, 0]
  - [59, 10, 1.337898340729462, 2.7295306972165316, 0, 5900, 1, 6, 10, 0]
  - [60, 10, 1.0402339356383534, 2.34052826991643, 0, 6000, 2, 6, 10, 0]
  - [61, 10, 0.9734932907334277, 2.359134482658104, 0, 6100, 2, 6, 10, 0]
  - [62, 10, 0.9772018548103543, 2.2470050004102946, 0, 6200, 2, 6, 10, 0]
  - [63, 10, 1.6935371536742292, 3.240459301012503, 0, 6300, 2, 6, 10, 0]
  - [64, 10, 0.8551085899399462, 2.212201511146458, 0, 6400, 2, 6, 10, 0]
  - [65, 10, 0.8531027535264109, 2.3342087990399847, 0, 6500, 3, 6, 10, 0]
  - [66, 10, 0.519957037525246, 1.565826192328748, 0, 6600, 4, 6, 10, 0]
  - [67, 10, 1.0361851045707997, 2.4007284359540644, 0, 6700, 2, 6, 10, 0]
  - [68, 10, 1.900946488865523, 3.647300079534379, 0, 6800, 2, 6, 10, 0]
  - [69, 10, 2.062612270390604, 3.7843843338999132, 0, 6900, 2, 6, 10, 0]
  - [70, 10, 1.7734416560075887, 3.1522182880195277, 0, 7000, 2, 6, 10, 0]
  - [71, 10, 1.8075954223300987, 3.374375105726159, 0, 7100, 3, 6, 10.01, 0.01]
  - [72, 10, 1.3926831067728613, 2.8327703938044877, 0, 7200, 3, 6, 10, 0]
  - [73, 10, 1.6285227363451773, 3.3592542085856048, 0, 7300, 2, 6, 10, 0]
  - [74, 10, 1.7678396125119962, 3.2933348306971615, 0, 7400, 2, 6, 10, 0]
  - [75, 10, 1.9255840610578863, 3.157371705175838, 0, 7500, 3, 6, 10, 0]
  - [76, 10, 1.4301303253033462, 2.8501060947190675, 0, 7600, 2, 6, 10, 0]
  - [77, 10, 1.7354087878315192, 3.1344674720001766, 0, 7700, 2, 6, 10, 0]
  - [78, 10, 1.682003811850743, 3.113930475340062, 0, 7800, 2, 6, 10, 0]
  - [79, 10, 1.2810514215579605, 2.7513474292099858, 0, 7900, 2, 6, 10.01, 0.01]
  - [80, 10, 1.5759981750810692, 3.0696372406255823, 0, 8000, 2, 6, 10, 0]
  - [81, 10, 1.7631619474156606, 3.314934617015711, 0, 8100, 2, 6, 10, 0]
  - [82, 10, 1.2500565468374654, 2.7949327072693504, 0, 8200, 2, 6, 10, 0]
  - [83, 10, 0.3935068697004336, 1.2947437897330063, 0, 8300, 2, 6, 10, 0]
  - [84, 10, 0.2759035742568479, 1.2346822262386712, 0, 8400, 2, 6, 10, 0]
  - [85, 10, 0.3117789398179828, 1.2722365120934283, 0, 8500, 2, 6, 10, 0]
  - [86, 10, 0.25230622619912524, 1.1397944649057503, 0, 8600, 1, 6, 10, 0]
  - [87, 10, 0.42715039726393444, 1.483151329514576, 0, 8700, 2, 6, 10, 0]
  - [88, 10, 0.830244961591703, 2.062428523258114, 0, 8800, 1, 6, 10, 0]
  - [89, 10, 0.5335987383691656, 1.838806928264523, 0, 8900, 1, 6, 10, 0]
  - [90, 10, 0.5223113418459544, 1.6707795696602432, 0, 9000, 1, 6, 10, 0]
  - [91, 10, 0.24108592635395104, 1.1822324860753357, 0, 9100, 2, 6, 10, 0]
  - [92, 10, 0.35927027897456637, 1.2527307311057607, 0, 9200, 1, 6, 10, 0]
  - [93, 10, 0.3321357564159611, 1.333702979555576, 0, 9300, 1, 6, 10, 0]
  - [94, 10, 0.3449005679288639, 1.3317207113142318, 0, 9400, 1, 6, 10, 0]
  - [95, 10, 0.3381607531802924, 1.21340676473289, 0, 9500, 1, 6, 10, 0]
  - [96, 10, 0.5095036957048109, 1.5892781286799793, 0, 9600, 1, 6, 10, 0]
  - [97, 10, 0.5178281356321163, 1.6686541266545243, 0, 9700, 1, 6, 10, 0]
  - [98, 10, 0.3064301933670389, 1.1655175125700865, 0, 9800, 1, 6, 10, 0]
# checksum fnv1a64 27cc84476aa93bd3
