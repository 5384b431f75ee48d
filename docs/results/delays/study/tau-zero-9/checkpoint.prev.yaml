taugait_checkpoint: 1
generation: 99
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

rng: 7081939802607547141 11970481219740407012 5075379388471327030 1558978118307929723 15007106256024039228 3302487542070747289 8274632389756464797 17249988534316253036 6523178523520469034 1181061133901708109 5250992019433536852 15425157014755899562 6148057403202328939 13671473480249210385 12360155635764759455 7031471636580905465 12667115495895595053 1234736720884526044 1970691899547678671 17840146099015971377 17824456698654475848 13822696477054462180 17714253320110778571 13239404898972044316 8377988092100648642 10188323432727632925 14919288246367827407 17181490982734441929 2302244189700450516 7416347267641807574 1340152601344012443 6916483430449077119 14943027172234175173 8472354574647502027 15839926737299695780 14132196028840946215 14034967597229628761 11923439391869171668 9560502479308885131 7021437549891177859 14364223544343842464 4616355840464380358 11791911254004939712 1714607563825950250 4465748865610573574 4429439768039988422 15269453964927716421 1033118009624874517 4701924700651745466 12353562886286469205 12121108258727991845 14003993200378097472 4620125135741832030 10652361223099544063 5674287137616558406 9721469357059885622 9155973461352184295 18307298523060106809 7110633505365693964 12258669429223908058 13753443234815986881 17281814910514856132 18149424121064562831 16854875669916067319 6475192490721442311 2630488569898714253 3484599998093152323 11963676264361746498 11458100867067258499 5320711540222219708 1898895311897453136 11706686503531742629 2270076860865288509 18103539260191585537 10786809307735297524 18222564651877272897 9408272066026407291 4854127829284759104 9600005855262717732 8004846376451202997 3420647606417387895 749445457925759262 9058481242997699598 3396740142053384455 8778585650007457594 1434056387367566234 14135721122611680294 7370104729163572262 16482920693944812560 15987014295218620559 7253549182796985459 13647198122409877982 2720842842005703780 4347657751480621807 4925560185201780284 4046461678052850561 9801402668196307254 18439600039275640440 5071496865209627513 10691688937964291284 15896272261505720144 2871954602459788583 7456974526657176737 15367289575653996424 1493003559780698723 3868942289318137473 4225559001876240236 6102294996037608673 16061313232691366317 18068704584541790051 2100066344495681156 8393558259770217604 5806235280237083350 172810546933001898 2548194510649551280 2935911684207798768 10360113626868565419 16003842598387730607 7008048340711560030 18202176107329507974 4788577738493576454 3043408014842743926 11175349663565967528 1883779469982406681 3691012654736083018 16474830746486557868 8405098905906498034 16204875764852775691 3914801309817160459 11509241782451447137 13687802392740921382 720011981167438512 3311441612977286677 5558952066864092681 17029485172075735185 9214390430176160901 1044784732328187158 948285863403465881 10080942717765850222 5114907645385270504 12702441822572354718 11151515932240146341 3063437801082718285 2716129707575254428 152375881251287462 15235490943174930995 9201979293304689429 10437513407286402735 8719939680963377431 15595110533617286307 8240147418630252862 13725100936955482656 11808538808897845694 7872808603662808353 7918104734669319711 14652750254772444276 10554748887677276216 5598193245494510080 6767658660753493879 11212453732769546828 10988400803933592377 15840181047312101400 776128865088301377 16855409284019228031 3631511825707446668 3199986913226701248 9827282708371725952 4211278805246151331 6979517298808052254 15737651355463109026 14890621764418104129 1012579387030011363 12695765317291426219 6756067056374991317 14470509867353091772 432843142125445349 7582448279922613068 6573084451444560849 16121977455826277667 9369605102427932438 5598410973901036724 17710245527823415219 10803607743228197968 4292630198488597107 8322206511205248079 1560617210791403852 7856083254057630086 7890961966447127611 409101970083449640 15290700180137244451 7599521079891875567 16287371988929721739 14394912091576671094 14715356303717256912 15704095509341231230 3803905602100208545 69592850592514562 1082540012107758991 8521755337294808443 7852786411910923027 12625087253501326748 18204671338148695596 11552234837303694797 12222685088306332205 9880433177368318625 10716062284748485118 12263287405285122892 1494504774753971308 8618919673545350386 10186071799087202739 17048786929732555273 13796197286307089939 16456615529003690380 10932586027072651879 11076105714577292604 9323095948298035315 8547471795425721911 14964878578493645965 17260643134299560812 11097650115278511506 17397720143528645135 1206452926786405543 8235293791081313964 43900877022745637 9267359000067698077 3151773952712406867 13610041254915277766 8968578281236604682 548680848164518664 12777162258418853544 8617678741413153252 13919001518683403044 11851791698324637825 16446830466325184001 7314394864218779790 4807998522075777716 16672220005322981081 12906291454079363077 12789364039986947497 9145615548305433413 13856582304920281032 18083299002844680001 682584527144578107 3445213043314071565 6352632740293984771 14600551429523851340 11694405888069919930 15296648690041495703 4672598623744994204 2436728504232702030 9086521124848587735 7356663054388927452 6225202438663618659 5086733695036265906 7334030536671656096 452730429345523517 5766770647253521825 5315461563916348291 5279355738369349304 11138016275514322399 9327161698223329646 828531881481655473 4162144560593571131 7155584659591477892 9427553433722505708 9790004458726335256 1104411987374517517 14036095158922900673 5515082113131548291 18307817168225043429 283752141844092083 1611559558456751703 3361360335682931664 14506039355431102831 5577023296297111853 9498775535463211322 6829631340845538498 17834990113176868080 1267343432087383081 3770015673870978896 12626819830210673640 3017804976352034952 3569781626886607449 12391394639089926355 2665205486020020628 12641826286455861885 2448125745166238694 4971304108730801158 430984313318165018 17933432550905507945 14059503691952200710 8305631183947201462 13621268679996648646 16516870159155189686 13956800203391428120 5292346325119768362 12512897290220707100 9546212098779208523 7095038059859719325 6354868582062641587 14438846936717814754 11047747219692839376 17827832475612925259 13216568185404934176 2817267480880543016 5066445546603441981 12296925035555538405 3241613525546228548 2863512513273551669 10108149247096943951 1434940590032405739 6487223610205305887 22
next_genome_id: 10000
next_species_id: 198
threshold: 6
innovations:
  next_node: 15
  next_innovation: 32
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 10, 22], [1, 13, 28], [1, 14, 30], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 11, 24], [3, 12, 26], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 9, 20], [9, 6, 21], [10, 8, 23], [11, 5, 25], [12, 6, 27], [13, 6, 29], [14, 7, 31]]
  splits: [[1, 6, 13], [1, 7, 14], [1, 8, 10], [3, 5, 11], [3, 6, 12], [4, 6, 9]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.04807031227271996, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5031229565479071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.416439808896228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.010332833432384225, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7068248109681907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.27310333869664316, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.181991770140515, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9271898897455713, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6174467113058508, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.24216249442267046, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7323297108890086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10356862891919372, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1552834893513919, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7489665175807103, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.34030393664458947, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4152812782987363, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1652850688062799, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.04171837136887957, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.48663154515347445, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3735620305912495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.415262518722057, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.09353654961968205, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7430945021277495, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4100384272538574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1016406086562711, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.181991770140515, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4639254037956682, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6005920973794712, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6581100252641603, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3520745470456412, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3153727741175037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.18011190048066256, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1552834893513919, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4290932140909063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.34030393664458947, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1729753531283503, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.114979701810414, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.04171837136887957, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13310975508480127, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.169146999101387, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6622322482484716, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.12496506838495719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7068248109681907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8079555538457783, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4729934779946609, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8061844488988664, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5502612412106966, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.39043243339661926, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5888529665607354, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3348233736502227, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7399163231480004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.26060108569941065, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.27981858254438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5853710674228827, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4191367697614735, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.06413479127584164, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.15715187946419856, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5031229565479071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.45100297304663184, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7809782885821412, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7430945021277495, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10211649883620624, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6181419447804501, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5002600295219093, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.152092480799471, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2953077780199249, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.18874089336996677, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3153727741175037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.18011190048066256, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1552834893513919, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4290932140909063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1290041980772208, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5589634064101363, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.27747103456360955, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7157848041990316, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.615227113165498, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6810894824499554, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03781642098751825, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7388450949663212, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.05463297200732631, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2954690937335213, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7144632502999309, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2644081872833968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6629377691396667, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2227775303223648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2774424707604364, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.03245592106356454, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0791919151573524, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7489665175807103, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.19437189140795597, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3502504386505536, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.25453220121658005, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.04171837136887957, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.35193659928705534, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6500109506959079, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.41082373255907195, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5291505454579852, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8768305924744646, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13013150658964856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.181991770140515, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5746982492202568, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9554239194479505, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.07051300064750121, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8903941829381405, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4043294504859931, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10356862891919372, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1552834893513919, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.12904802719353542, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34232007009478027, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.20671049596523575, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5953568070130356, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.448688263020911, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.05369577536766901, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5031229565479071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.416439808896228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.07888402075061776, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7068248109681907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4394762185049408, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5772886810829614, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7897239382375818, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1691347097441962, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9415690552410838, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5780711243702459, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.830866458929203, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10356862891919372, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1318042485571311, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.33889673822885613, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1290041980772208, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4152812782987363, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.21839987380795275, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.12067498065655302, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9607387126797822, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5031229565479071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.012438178279498446, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7809782885821412, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6913365078555516, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3305043828485063, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.503370197716228, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.36731560433828, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9826850366413638, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6174467113058508, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2233092696995207, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.41754982571791677, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.12071003632375188, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9617292975562762, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4356546590254829, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7489665175807103, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.48797934447866087, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8741449493644349, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4918744095953252, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5644063480119853, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5867106301509188, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3735620305912495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03781642098751825, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36922070048205463, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.41943957530791076, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8977267920945442, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7889128385378044, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.5855800284644577, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.351745598001025, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5115193539100479, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.24216249442267046, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7323297108890086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5721143544828324, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1567058178741043, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7489665175807103, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6103216406710519, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4152812782987363, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1652850688062799, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.04171837136887957, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8957867008262078, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.27548513026481114, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.416439808896228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5005917043413372, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4763648993523542, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13013150658964856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0811867769268233, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.939727932802188, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8009906899367905, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9554239194479505, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.08512856678087388, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.036022616646620376, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9796695919022815, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10356862891919372, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.151573189897382, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5239357546782133, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34232007009478027, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.44914857813224596, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5953568070130356, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.448688263020911, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3678861696722359, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.27548513026481114, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.30906848725327296, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8754295910782516, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7416780547680537, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6952445144601276, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2182809139613251, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9034697599757842, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.183596340999712, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.152092480799471, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6514882307082692, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7759789275758939, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.17098524424216294, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.43344615791775754, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.15468902930327844, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1290041980772208, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.37414055038159055, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.439308266548331, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0891191008949839, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13310975508480127, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5031229565479071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7544740127643428, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.12496506838495719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7068248109681907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8079555538457783, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7144632502999309, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8061844488988664, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.14682681830088934, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.39043243339661926, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5258719429983849, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5458218517103646, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.41046361761426564, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.26060108569941065, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.27981858254438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5853710674228827, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4191367697614735, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09539757879189976, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9307241993167215, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5031229565479071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.45100297304663184, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7809782885821412, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5348807538938374, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.23011558536810225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6181419447804501, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.705677579255547, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.152092480799471, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.18874089336996677, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3153727741175037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.03245592106356454, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0791919151573524, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5676731150295231, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1290041980772208, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9105912912349965, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1705062070929358, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0891191008949839, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8427429016350884, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.18316831684717916, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6622322482484716, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7809782885821412, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.403904401925897, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7169212877110162, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3223565414718847, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.183596340999712, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.0505872032019542, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5156854190191861, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.18874089336996677, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5245108958213306, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7512573554608171, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.26463770027008104, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4290932140909063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1290041980772208, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9105912912349965, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.01660786225839575, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.04171837136887957, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.04807031227271996, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5031229565479071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3781558893004275, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.09353654961968205, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7068248109681907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13013150658964856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5772886810829614, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7897239382375818, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5175016909817733, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.052852891726789294, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.24216249442267046, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.848325217006394, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10356862891919372, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1552834893513919, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7489665175807103, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5936930561366633, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.10576559432759303, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5093099578142118, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6503403132208909, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.12987434497024164, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30834031806601925, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.416439808896228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.05574407921149867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7068248109681907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13013150658964856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5772886810829614, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7810551452057592, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2644081872833968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.46989224878852676, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.318766012215748, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2227775303223648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7323297108890086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.44156544030885103, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0791919151573524, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.33496136576447844, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.27981858254438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8250695354515326, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.01660786225839575, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.598492855948911, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2808624527170028, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8251573842698556, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.416439808896228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2157766150391083, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7068248109681907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6030894451707745, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2737665049984344, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5175016909817733, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7098190371605577, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.06790076872478829, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5386249212570571, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1018977568123125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10356862891919372, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1552834893513919, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.12904802719353542, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.34030393664458947, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2926852402497071, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3185417731610559, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2359195709105864, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.36542828264204485, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0120291385472417, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03781642098751825, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.05574407921149867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7507271828357356, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0342774003771558, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.97527909387423, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1479124068211638, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0337593052480138, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6174467113058508, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.606928275800457, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6521589348123369, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7323297108890086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0108264097656892, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8092022399700337, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7489665175807103, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34232007009478027, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3502504386505536, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.01660786225839575, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.21296410103331523, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1133015319158574, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.989735345655572, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3781558893004275, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.44315877463111314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1055759615787806, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.056114545493565704, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5772886810829614, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7144632502999309, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9778869029274541, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6005920973794712, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8690750085390146, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6723435891085522, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.848325217006394, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10356862891919372, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1552834893513919, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7489665175807103, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.0703909485849552, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2919237946062704, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.40256939724110463, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.04171837136887957, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9992071021036384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.27548513026481114, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.416439808896228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7831482570663963, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3043045538139626, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.056114545493565704, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3491253938659304, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7144632502999309, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5175016909817733, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9415690552410838, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4230697169615243, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.24216249442267046, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5525377860165116, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.17098524424216294, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1552834893513919, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.0702342126291165, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1644147172237116, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4152812782987363, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.21839987380795275, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2359195709105864, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9111319441232433, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3735620305912495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.416439808896228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.010332833432384225, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7068248109681907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9037781486747198, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5750846728951178, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.181991770140515, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9271898897455713, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4590710024142983, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.15025838567415473, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7444092527769961, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.499825286242996, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10356862891919372, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.04608841172243948, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.473600090493697, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.31437044571299544, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.34554618663517317, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6843544896089825, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.14412627274024098, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.14410516619940716, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3395659022733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.006547423026267, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7113984878150517, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7507271828357356, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6195335766960417, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.069580598912688, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.501752837193803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0019483365630855, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6174467113058508, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.31280573202529927, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.388494132120409, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7323297108890086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2544035691051387, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4356546590254829, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.473600090493697, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.34030393664458947, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3502504386505536, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3799951462983001, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.21296410103331523, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2808624527170028, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5031229565479071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.40592932389779657, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8391526440868053, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7430945021277495, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6030894451707745, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8693438873668118, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6181419447804501, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.183596340999712, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.152092480799471, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7310634139703136, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5386249212570571, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3153727741175037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10356862891919372, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1552834893513919, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7463574110955951, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.34030393664458947, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6533053439802784, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3657097958355008, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.03499249297057916, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.33173697531504787, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7260605968989973, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.416439808896228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7113984878150517, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4763648993523542, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9169253721517295, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0811867769268233, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.784138938942048, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4154072777122063, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10261335969429908, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.31280573202529927, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.42656672344631685, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3295276935992746, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1958785479719647, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1552834893513919, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2386107705285494, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.34030393664458947, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4152812782987363, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.40261448348483325, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6076493959903763, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.426537555445186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7342087957880192, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.013763039576368707, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3801528681386627, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6487083653994712, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.28008697092482837, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1347557509824155, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1180119056889408, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.152092480799471, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6314511410216329, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.46158605011772424, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7323297108890086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10356862891919372, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.04608841172243948, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.826666562370358, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1290041980772208, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1729753531283503, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5535793181831667, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.01957108393260376, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16707264751177653, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5031229565479071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.416439808896228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3123943461542628, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1038881625182102, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.27310333869664316, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.181991770140515, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5855727196684487, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6174467113058508, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.011975860930059756, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7323297108890086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.01800098348774093, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1552834893513919, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4290932140909063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.34030393664458947, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1729753531283503, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0441633438241003, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.42426434779141103, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07756344098205892, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4004928609666614, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.013763039576368707, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7459069277710267, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6487083653994712, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.28008697092482837, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1347557509824155, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1180119056889408, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7177542547859144, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6314511410216329, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.46158605011772424, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7323297108890086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.07416457757544914, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.444366007718636, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3572062225148689, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.19784518968904058, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6402816258134258, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0441633438241003, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.00031987403044037716, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.44605324853576045, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.18679328079008484, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.416439808896228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7036575063542101, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8856819421052029, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4058911035817574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9742424945524157, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.181991770140515, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.183596340999712, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.152092480799471, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.18874089336996677, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7323297108890086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3351549799076513, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1552834893513919, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8457446744769663, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.34030393664458947, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4152812782987363, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.01660786225839575, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.22919199273561444, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.08282463887237634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5031229565479071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03781642098751825, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7113984878150517, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7068248109681907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6195335766960417, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6183413861026945, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7144632502999309, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9271898897455713, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6174467113058508, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5674281933633252, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6521589348123369, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7323297108890086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8272712713055277, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.608029117799133, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7489665175807103, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34232007009478027, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4152812782987363, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.01660786225839575, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0585445978212793, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.04807031227271996, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.479737496535655, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.416439808896228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.05574407921149867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7068248109681907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9262817308330802, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6183413861026945, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.501752837193803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9271898897455713, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6174467113058508, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5674281933633252, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6521589348123369, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.637879014320011, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2544035691051387, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4356546590254829, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5502508041959827, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.34030393664458947, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4152812782987363, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.40261448348483325, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0585445978212793, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.28344938856929724, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4033303701906291, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.33592976339639913, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0582694582905825, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.42269505091429577, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.056114545493565704, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5772886810829614, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7144632502999309, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5175016909817733, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6629377691396667, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.15577171214895535, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.03311654412409304, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.21484102200272837, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10356862891919372, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1552834893513919, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.33496136576447844, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.0703909485849552, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4152812782987363, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7384707300868991, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2359195709105864, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.41342913814204707, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8767337831635862, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03781642098751825, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.295927894027096, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.16151853116705595, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2954690937335213, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6183413861026945, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7144632502999309, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2644081872833968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6629377691396667, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.22389593812409503, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.307777066856008, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.44156544030885103, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9788696225784097, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.44685286017686293, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.27981858254438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3502504386505536, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.25453220121658005, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.598492855948911, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8427429016350884, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.18316831684717916, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.416439808896228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7113984878150517, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1656917111519847, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.39054821112259885, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2755675624710985, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.501752837193803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9660217240911104, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9227079625819714, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.31280573202529927, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.388494132120409, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.163981503602631, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2544035691051387, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.0679548547215228, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7489665175807103, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.01360992543055728, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4152812782987363, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1334281888075035, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5096069459605157, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4610434484144137, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3773234608380044, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.416439808896228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.042851035534921866, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7117067507633228, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7169212877110162, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6776924607280477, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8061844488988664, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2912591715927924, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.03556340039285963, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5609423935250527, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1018679398944462, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10356862891919372, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4312202411083076, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4290932140909063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34232007009478027, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4152812782987363, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8972776077074999, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.448688263020911, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8810896497104058, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7342087957880192, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.013763039576368707, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.12496506838495719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7068248109681907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8079555538457783, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.425045899878469, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.641086038146418, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6174467113058508, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8025659191917879, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.39043243339661926, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7323297108890086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.121855113029972, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.41046361761426564, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4290932140909063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6871041168461858, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5853710674228827, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0441633438241003, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2551358657190837, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.19086744628858482, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5854377992069079, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14652554886217806, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8373587821725035, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6487083653994712, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13013150658964856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.013246464112674605, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1347557509824155, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1180119056889408, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7611122004604927, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.46107233168654727, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.24216249442267046, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7323297108890086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10356862891919372, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.25411607361042154, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4290932140909063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.19437189140795597, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2707829329403618, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0441633438241003, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.00031987403044037716, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.14410516619940716, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5031229565479071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.013763039576368707, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.05574407921149867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.341981046810123, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2954690937335213, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.647316001489984, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1347557509824155, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7352404885824217, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6174467113058508, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6314511410216329, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.46158605011772424, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7323297108890086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10356862891919372, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.04608841172243948, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.016316670937190025, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1290041980772208, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.670278681726974, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0441633438241003, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.21296410103331523, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.419873879641232, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9328021503877406, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6464318036551682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3913328875530888, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7507271828357356, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2954690937335213, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6183413861026945, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4613627917122107, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2644081872833968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6174467113058508, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8051855028922077, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.036022616646620376, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7323297108890086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.03245592106356454, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2726837320017048, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7489665175807103, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34232007009478027, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8741449493644349, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4918744095953252, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.21296410103331523, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2808624527170028, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5031229565479071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3263294840014365, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7702394253308105, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7068248109681907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6030894451707745, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.181991770140515, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5746982492202568, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.152092480799471, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.06790076872478829, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5386249212570571, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7323297108890086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10356862891919372, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.04608841172243948, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4290932140909063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.34030393664458947, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.20671049596523575, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4307836192165331, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.33622249638225693, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.04807031227271996, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3735620305912495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.416439808896228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7210865402388978, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6274465868273946, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2610374378223088, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4786397072667619, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7144632502999309, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.351745598001025, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2409060852806741, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.426000400324537, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.46286325959574204, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6125407892754401, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5721143544828324, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.026231373999024088, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.21567795444448734, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.023458585595232062, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1729753531283503, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3185417731610559, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.04171837136887957, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8957867008262078, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.27548513026481114, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03781642098751825, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6523863607319542, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6581184627429062, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0761003032453362, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0811867769268233, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.18178944069449432, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.756683997300749, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9843103169877994, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.08512856678087388, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.49577606893672926, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4762665568126934, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.752258687290048, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1552834893513919, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.15248220946096225, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.34030393664458947, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11820157757632388, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3176531783168668, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.598492855948911, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.621673522236621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8549368509759889, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.416439808896228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2800370733240074, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7068248109681907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13013150658964856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.12255101763035747, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.181991770140515, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4740451751864139, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9554239194479505, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.31280573202529927, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7427390596055342, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7335491843841022, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.03318965179277429, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.20241899403464508, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8122061347974937, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.35954617707501874, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3611752930734088, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5953568070130356, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.448688263020911, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.04807031227271996, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7342087957880192, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.013763039576368707, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7702394253308105, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6487083653994712, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13013150658964856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1347557509824155, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9271898897455713, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7611122004604927, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6314511410216329, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.24216249442267046, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.963683017019042, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10356862891919372, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1552834893513919, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7489665175807103, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.19437189140795597, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1729753531283503, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.225048912265376, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.00031987403044037716, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8726126583456669, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.18316831684717916, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6622322482484716, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.298086525736783, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7068248109681907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7169212877110162, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2184286203102057, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8061844488988664, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9804592116740721, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.43098037510066867, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.16222577586192977, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7512573554608171, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4312202411083076, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7489665175807103, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3660034941105267, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0804177755881812, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.01660786225839575, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.04171837136887957, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.14410516619940716, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5031229565479071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03781642098751825, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.05574407921149867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7507271828357356, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2861786264289832, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6181419447804501, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.183596340999712, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.152092480799471, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2284996816562493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2700055149469475, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7323297108890086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.18011190048066256, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1552834893513919, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.35055081837148394, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34232007009478027, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9105912912349965, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.01660786225839575, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.21296410103331523, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.45310501339624415, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3735620305912495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.013763039576368707, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.09353654961968205, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6487083653994712, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.28008697092482837, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5750846728951178, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.5564049564957765, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3979715309983325, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0879774926090584, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.754706292732178, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7444092527769961, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7039152247886294, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10356862891919372, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.04608841172243948, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7489665175807103, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4977588308959079, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.03709123838066955, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0441633438241003, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.00031987403044037716, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3678861696722359, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.08548995656786756, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.416439808896228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.010332833432384225, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7430945021277495, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.23011558536810225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6181419447804501, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9271898897455713, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4590710024142983, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.388494132120409, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2658189305988479, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.18011190048066256, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.04510467406311375, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4290932140909063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1290041980772208, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4152812782987363, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.01660786225839575, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7586532875919818, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13310975508480127, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5031229565479071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.23457962489042838, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8444790263140423, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1055759615787806, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8079555538457783, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.181991770140515, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6404205587945213, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5953134533458988, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.754706292732178, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.39043243339661926, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7323297108890086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3348233736502227, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5128028303833001, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2476246106102473, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.34030393664458947, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5853710674228827, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0441633438241003, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09539757879189976, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.04807031227271996, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5031229565479071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03781642098751825, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6227271385693528, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5348807538938374, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13013150658964856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7144632502999309, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9271898897455713, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6629377691396667, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.44606464183510974, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.47348604137551664, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.12071003632375188, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10356862891919372, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0791919151573524, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.44685286017686293, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.19437189140795597, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.48440286297150326, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3152201488437823, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.598492855948911, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5714503295372678, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3735620305912495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.19656070975888984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.019652426261691454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7040184894386177, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.106340189376434, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6667422616155974, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.072772229731783, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.24852781956512304, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16367380135020848, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7323297108890086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5674532434338193, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1567058178741043, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8395324418742689, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.34030393664458947, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1729753531283503, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.24291495482198544, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.04171837136887957, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5941449886341613, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.27548513026481114, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.416439808896228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.10657991104456599, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1489091120029133, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.27310333869664316, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4228572001489064, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6802594190493225, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4590710024142983, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5160293682101806, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6482367300033474, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1376414375283701, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.17098524424216294, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3815161946576089, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.34467351056513645, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.34030393664458947, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8548979843740747, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.21839987380795275, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.04171837136887957, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5651344369493749, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5216418701490537, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.013763039576368707, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9953811704350385, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6487083653994712, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.28008697092482837, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.54170771898224, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1180119056889408, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4900749706217362, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6314511410216329, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.46158605011772424, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7323297108890086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.21749037489842432, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.27039585915791325, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4290932140909063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1290041980772208, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.209997192976829, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0441633438241003, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2390368531930302, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.25039451341518437, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5031229565479071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.13333554846463047, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.05574407921149867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.28594619388565046, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2954690937335213, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6183413861026945, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1985323279171705, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0337593052480138, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7907806993933728, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6521589348123369, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3153727741175037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9211945288227741, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1552834893513919, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6925988840465949, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34232007009478027, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9105912912349965, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.01660786225839575, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.38759733481510394, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.04807031227271996, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5031229565479071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14652554886217806, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6227271385693528, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5348807538938374, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13013150658964856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.181991770140515, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9271898897455713, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9264836171193345, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.24216249442267046, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.12071003632375188, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10356862891919372, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1552834893513919, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7489665175807103, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.19437189140795597, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.15704344972254403, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.225048912265376, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.04171837136887957, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.615227113165498, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3171358529062475, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6464318036551682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1524316929893508, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0035608046438784235, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06745561858205318, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.5466398880481913, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2644081872833968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2844608992867592, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.037997975842097104, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3873935171003373, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.12071003632375188, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.03245592106356454, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0791919151573524, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8708457882643958, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1552294977755696, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8741449493644349, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4918744095953252, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.04171837136887957, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6012510569509697, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3735620305912495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.35790556185123507, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.010332833432384225, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4361428021596163, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2610374378223088, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7399287148811402, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2652082484012155, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.351745598001025, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5115193539100479, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5818583773307778, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7323297108890086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5721143544828324, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1567058178741043, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4290932140909063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.072292716827335, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1729753531283503, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1652850688062799, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.04171837136887957, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13310975508480127, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5031229565479071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.416439808896228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.05574407921149867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.023568140753027045, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8079555538457783, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5772886810829614, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7144632502999309, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5175016909817733, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.348466882786722, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4230697169615243, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5685261818203422, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7323297108890086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.09241031608926828, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1552834893513919, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.33496136576447844, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.27981858254438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5853710674228827, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3185417731610559, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09539757879189976, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5616449352569263, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.23666183910209204, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.19656070975888984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.12496506838495719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7068248109681907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.820873425691827, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.181991770140515, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8061844488988664, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.24852781956512304, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.39043243339661926, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7323297108890086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3348233736502227, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3015933789519307, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.26060108569941065, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34232007009478027, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4253068837405667, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1652850688062799, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.04171837136887957, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.28344938856929724, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8251573842698556, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.255181562923291, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.05574407921149867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8523146349800939, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.056114545493565704, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2587413957134488, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7384108115080589, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5175016909817733, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2120035280777554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4230697169615243, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.24216249442267046, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28949010742640857, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.13285031716366055, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1552834893513919, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.46192655321052045, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.0703909485849552, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9041330399235037, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3185417731610559, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6223153884141583, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.04807031227271996, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8767337831635862, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9081567955157921, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9854281883910175, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5772994908697535, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2954690937335213, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6183413861026945, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7144632502999309, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2644081872833968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.42526297406620905, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3545489086921575, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2227775303223648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7323297108890086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.44156544030885103, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0791919151573524, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.44685286017686293, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.27981858254438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3502504386505536, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6268011834046766, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.598492855948911, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.04807031227271996, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5031229565479071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.730932332263429, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.010332833432384225, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7068248109681907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.681016418241597, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.181991770140515, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9271898897455713, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6174467113058508, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6482367300033474, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6328402141003442, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9361289458343287, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.40673005138107304, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7489665175807103, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34232007009478027, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6890842558162262, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1652850688062799, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.04171837136887957, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9992071021036384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5031229565479071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3157275614097781, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7831482570663963, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19087160135891312, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.27310333869664316, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7458524762298063, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.181991770140515, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5587777400158014, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9415690552410838, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.27005121468257154, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.24216249442267046, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5376709796510458, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.08113219915166389, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1552834893513919, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.33889673822885613, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1290041980772208, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4152812782987363, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.017825242944258024, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8478648470714758, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5572931777251491, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.19335898947533497, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.416439808896228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7831482570663963, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7551382608980806, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.31626577787661025, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5212361396494969, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.14294445384115817, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6055377434912543, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9415690552410838, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.388494132120409, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4043294504859931, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10356862891919372, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1552834893513919, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5339995014366093, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34232007009478027, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6646297668116834, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8190916414945273, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5338479592558085, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9873650741596259, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5031229565479071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.19656070975888984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6227271385693528, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5348807538938374, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13013150658964856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.181991770140515, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.061283307816739, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7611122004604927, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.24216249442267046, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6355925162277769, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5228144111893231, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3015933789519307, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7489665175807103, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34232007009478027, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.15704344972254403, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.24271761294558925, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.04171837136887957, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7587937021331351, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3735620305912495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6622322482484716, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0065695140121962, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.201407932288368, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8079555538457783, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7399287148811402, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.5855800284644577, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.351745598001025, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.27671642103041405, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1042966589029939, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7323297108890086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.43390064960677716, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.485651327349787, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.26060108569941065, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.34030393664458947, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5853710674228827, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4191367697614735, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09539757879189976, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.47359819686485505, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8251573842698556, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.19498983436581613, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7113984878150517, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2136017177081406, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6195335766960417, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.06591070413063993, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.23180625932111631, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9271898897455713, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4590710024142983, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6104725585936139, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.24216249442267046, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7323297108890086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10356862891919372, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1552834893513919, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.33496136576447844, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.0703909485849552, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4152812782987363, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.40261448348483325, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9612322850557875, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.41930208859145734, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.546502356254276, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0032762404133542, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.12496506838495719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4361428021596163, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.180530805112749, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7399287148811402, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7052714981827886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4146311960017273, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.08294817743505356, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16367380135020848, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7323297108890086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5721143544828324, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.41046361761426564, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4290932140909063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.27981858254438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.074364291989179, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4191367697614735, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.04171837136887957, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.04807031227271996, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7301851699491265, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.06379520901984259, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.010332833432384225, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7068248109681907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5665022829035096, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.181991770140515, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.385161654791727, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6174467113058508, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9032590773569138, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7323297108890086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.028731643833802667, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6757656307468635, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9146113609660231, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.43248371513096157, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1729753531283503, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6228567951393078, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.00031987403044037716, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5598503961943624, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.27548513026481114, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.57368963831367, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1194894093172865, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4763648993523542, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08238311772470241, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.888647010487629, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.181991770140515, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4154072777122063, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9843103169877994, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.08512856678087388, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.036022616646620376, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7323297108890086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8312762026175871, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1552834893513919, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5239357546782133, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.34030393664458947, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11820157757632388, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.816984034856833, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.14734147051384827, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.04807031227271996, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5031229565479071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03781642098751825, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.05574407921149867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7507271828357356, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2954690937335213, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6183413861026945, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7897239382375818, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5175016909817733, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6564100779658615, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6521589348123369, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7323297108890086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.23639210482103817, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4356546590254829, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7489665175807103, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.12491355145918362, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.03286663745757902, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.01660786225839575, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6503403132208909, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.04807031227271996, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1525550520531318, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.416439808896228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1888383780274786, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7068248109681907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1959360448677559, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5772886810829614, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7897239382375818, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5175016909817733, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3363206741649481, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.24216249442267046, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7323297108890086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.018983816810097226, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1552834893513919, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.33496136576447844, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0669949710492355, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5759033168164902, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.01660786225839575, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6503403132208909, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5616449352569263, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5031229565479071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.19656070975888984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.019652426261691454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5772994908697535, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1727293195355955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.181991770140515, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9271898897455713, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.02787254475111428, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.24216249442267046, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1376414375283701, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10356862891919372, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1552834893513919, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7489665175807103, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.19437189140795597, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0833453634015529, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.225048912265376, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.04171837136887957, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.04807031227271996, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3735620305912495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03781642098751825, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.05574407921149867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7068248109681907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.03266442851387813, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7399287148811402, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7897239382375818, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5175016909817733, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5115193539100479, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.032434303967428496, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7323297108890086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.25195131889309397, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1552834893513919, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4290932140909063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5936930561366633, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1729753531283503, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1652850688062799, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6503403132208909, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07380294541180907, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3735620305912495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03781642098751825, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.488385123071997, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0957977512189612, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2610374378223088, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7399287148811402, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.5855800284644577, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.351745598001025, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5115193539100479, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16367380135020848, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7323297108890086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5721143544828324, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1567058178741043, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4290932140909063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.29640999384038713, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1729753531283503, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1652850688062799, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5208537198116372, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.04807031227271996, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5031229565479071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03781642098751825, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.07756241200426461, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7068248109681907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13013150658964856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7399287148811402, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.5855800284644577, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17687246153864455, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5115193539100479, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6870758107529582, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.24216249442267046, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7323297108890086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5721143544828324, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1570456778897986, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.113454084623611, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.697468840849944, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1729753531283503, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.22812241507340855, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.192760677892091, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.04807031227271996, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5031229565479071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.416439808896228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.010332833432384225, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7068248109681907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.27310333869664316, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.181991770140515, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9271898897455713, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0012768229705857, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.24216249442267046, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7323297108890086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10356862891919372, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1552834893513919, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7489665175807103, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6338782781244101, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4152812782987363, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5793668438793562, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.04171837136887957, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.04807031227271996, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7594055377738442, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.45100297304663184, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.010332833432384225, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7430945021277495, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.23011558536810225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7833757653907312, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0496354660762715, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6174467113058508, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4088762685750047, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3153727741175037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10356862891919372, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1552834893513919, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4290932140909063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.34030393664458947, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4152812782987363, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1652850688062799, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9777808010265164, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.04807031227271996, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6617372028511916, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.416439808896228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7113984878150517, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7068248109681907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06221766496401404, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1099548889204556, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7314338147819677, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5592719695252124, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4590710024142983, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.31280573202529927, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.388494132120409, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7323297108890086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.993032889223324, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.0679548547215228, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8801296358035924, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5935372686933287, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4152812782987363, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.40261448348483325, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0585445978212793, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.04807031227271996, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8533345028626045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03781642098751825, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.010332833432384225, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7068248109681907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.27310333869664316, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.134004842766516, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.5855800284644577, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.351745598001025, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5115193539100479, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7349175382032738, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1765628577452671, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.17098524424216294, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3815161946576089, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4290932140909063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.34030393664458947, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1729753531283503, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.28929383059831393, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3274887616495422, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.04807031227271996, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5134688816631707, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.416439808896228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.010332833432384225, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3958950806421657, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2610374378223088, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7399287148811402, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6106908100629163, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6055377434912543, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.06507604682945756, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.07051300064750121, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16367380135020848, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4043294504859931, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9849358197700526, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4150895218093056, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4290932140909063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.34030393664458947, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6646297668116834, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5953568070130356, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.17833742922836518, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07756344098205892, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7342087957880192, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.416439808896228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.010332833432384225, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.22404537627214682, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.28008697092482837, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.181991770140515, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1180119056889408, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9843103169877994, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.08512856678087388, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.036022616646620376, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7323297108890086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10356862891919372, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8433585732684344, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4290932140909063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.34030393664458947, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11820157757632388, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3176531783168668, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.00031987403044037716, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.04807031227271996, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5031229565479071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.022535693443694, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6227271385693528, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5348807538938374, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06745561858205318, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6771096065367503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.01803515812882, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7611122004604927, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.036022616646620376, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.12071003632375188, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.13128677621036888, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1552834893513919, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7489665175807103, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.19437189140795597, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.15704344972254403, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4918744095953252, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.21882575979456695, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.615227113165498, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3171358529062475, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6464318036551682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7809782885821412, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5348807538938374, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06745561858205318, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4613627917122107, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2644081872833968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2844608992867592, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.35008969152283326, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.12071003632375188, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.15361018899923046, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0791919151573524, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7489665175807103, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8009730555025728, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8741449493644349, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4918744095953252, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.04171837136887957, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.04807031227271996, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5031229565479071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.416439808896228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3335547764402697, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7068248109681907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37533664756158674, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9463788220508291, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9271898897455713, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6174467113058508, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.27600946244963903, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.35378393685521903, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7323297108890086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10356862891919372, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1552834893513919, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.473600090493697, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.34030393664458947, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4152812782987363, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1652850688062799, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4540644985370502, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1133015319158574, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8966904611650155, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.416439808896228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7831482570663963, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1055759615787806, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13013150658964856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.565299655250263, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6055377434912543, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8537822955443333, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.754706292732178, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7444092527769961, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.848325217006394, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10356862891919372, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.04608841172243948, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4290932140909063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34232007009478027, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1729753531283503, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0441633438241003, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.448688263020911, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.10198800768753061, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.59493315735648, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.12646547408036296, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9082941669961972, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7117067507633228, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13013150658964856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.181991770140515, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1546980063296994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9554239194479505, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.06327702251637429, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5609423935250527, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4043294504859931, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10356862891919372, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1552834893513919, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4290932140909063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34232007009478027, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6646297668116834, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5953568070130356, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.448688263020911, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2808624527170028, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7722705791214307, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6622322482484716, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7831482570663963, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7068248109681907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6030894451707745, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7144632502999309, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8061844488988664, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7098190371605577, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.39043243339661926, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.45167816471973, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10356862891919372, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.32278762485287, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.26060108569941065, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.27981858254438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5853710674228827, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4191367697614735, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.03499249297057916, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5541621066410976, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5031229565479071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.45100297304663184, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.48162431246502474, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7068248109681907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13013150658964856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5772886810829614, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6181419447804501, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5175016909817733, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.48538874526196113, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5565752446962302, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3153727741175037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.18011190048066256, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1552834893513919, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4290932140909063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0005680213611918, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7874544463159674, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.01660786225839575, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0891191008949839, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10516508939354552, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5031229565479071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6622322482484716, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.12496506838495719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7068248109681907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.27310333869664316, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6337460389008878, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9271898897455713, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6174467113058508, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3304938297452503, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.39043243339661926, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7323297108890086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5247659104148731, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1552834893513919, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.26060108569941065, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.34030393664458947, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4152812782987363, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1652850688062799, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09539757879189976, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.04807031227271996, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3472158785388332, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.46503329887908773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2670539158386983, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5772994908697535, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9282284644842091, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7144632502999309, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.265045512249545, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6629377691396667, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2227775303223648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7323297108890086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.924596091934301, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6456860904561337, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.44685286017686293, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34232007009478027, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2985990406917043, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1652850688062799, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.04171837136887957, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13310975508480127, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5031229565479071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6464318036551682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14316380582922986, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4118605530751088, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8079555538457783, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.0740484185226005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7453431892222543, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8061844488988664, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2844608992867592, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.036022616646620376, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.12071003632375188, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.03245592106356454, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.41046361761426564, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7489665175807103, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.19437189140795597, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.596250840898029, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6798686276758987, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09539757879189976, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.615227113165498, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4535682951489059, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.013763039576368707, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14054722349203563, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5348807538938374, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06745561858205318, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9488601366706297, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.14493422824029, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1180119056889408, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4429267492406783, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6457094437210604, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.14467408379526, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5973396255215438, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.03245592106356454, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0791919151573524, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4290932140909063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.19437189140795597, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1729753531283503, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0441633438241003, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.00031987403044037716, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5521237927101441, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3171358529062475, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6464318036551682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2697416127296608, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5348807538938374, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2019237364875069, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.21382237432493967, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2644081872833968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2971192677147525, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.036022616646620376, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.12071003632375188, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.15822912771518877, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0791919151573524, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9258904486373828, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2898796054873846, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.692619966154565, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4918744095953252, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.04171837136887957, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.28344938856929724, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.231041661907909, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.416439808896228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3201805173057409, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1055759615787806, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9037781486747198, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5772886810829614, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7144632502999309, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1436636911299933, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6005920973794712, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.754706292732178, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.24216249442267046, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7151757012944939, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10356862891919372, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.04608841172243948, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.24110001172777562, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.0703909485849552, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1729753531283503, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3185417731610559, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2359195709105864, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3678861696722359, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6500109506959079, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.416439808896228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.537784940329916, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.34359372827169715, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.23011558536810225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5509481106159255, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6181419447804501, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.183596340999712, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.152092480799471, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.07051300064750121, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5609423935250527, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.24800495518007828, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.18011190048066256, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3200885836983901, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.0793785165788431, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3047825833777721, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6540654822191052, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8601647189172118, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7396351772596278, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3660007888973258, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5031229565479071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.18766696681491243, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6227271385693528, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5348807538938374, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13013150658964856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5772886810829614, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.181991770140515, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1782094459036364, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7611122004604927, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.24216249442267046, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.12071003632375188, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7881229554606294, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1552834893513919, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.33496136576447844, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5936930561366633, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.10576559432759303, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.225048912265376, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6503403132208909, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9992071021036384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.27548513026481114, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.569379854473997, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.019652426261691454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5772994908697535, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1217650506536128, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2753471127261795, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.181991770140515, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5587777400158014, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9415690552410838, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6482367300033474, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3103310387381288, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.924596091934301, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6228863345607671, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7489665175807103, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34232007009478027, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0833453634015529, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5069042579435776, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.04171837136887957, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5967849934597709, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3735620305912495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.416439808896228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.010332833432384225, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.03137097277859335, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.056114545493565704, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5772886810829614, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.5855800284644577, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5175016909817733, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6629377691396667, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.27154534934025853, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16367380135020848, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.0011071479128528239, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.18786207415131728, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1567058178741043, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4290932140909063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.0703909485849552, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4152812782987363, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.04500802474652088, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2359195709105864, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6523847017536306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5031229565479071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.416439808896228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7831482570663963, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7507271828357356, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2954690937335213, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6183413861026945, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7085605020840653, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6055377434912543, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6174467113058508, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.07051300064750121, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5609423935250527, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7323297108890086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9211945288227741, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4356546590254829, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6507683669934741, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34232007009478027, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3502504386505536, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.40251092722606713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8068582346777764, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9992071021036384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.27548513026481114, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0742582777335104, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7831482570663963, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7416780547680537, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4266339353735532, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3491253938659304, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.181991770140515, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5587777400158014, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9415690552410838, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2843538051243516, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.388494132120409, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.830866458929203, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.17098524424216294, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1552834893513919, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7704928822531596, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1290041980772208, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4152812782987363, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7046680684276827, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5338479592558085, enabled: true}
species:
  - id: 0
    best_fitness: 1.0183331697741278
    last_improved: 18
    created: 0
    members: [9900, 9901, 9902, 9903, 9905, 9906, 9907, 9908, 9910, 9911, 9913, 9914, 9915, 9916, 9918, 9919, 9920, 9921, 9922, 9923, 9924, 9925, 9926, 9928, 9929, 9930, 9931, 9932, 9933, 9935, 9936, 9937, 9938, 9942, 9943, 9944, 9945, 9946, 9947, 9948, 9949, 9950, 9952, 9953, 9954, 9955, 9957, 9958, 9959, 9960, 9961, 9963, 9964, 9967, 9968, 9969, 9970, 9971, 9972, 9973, 9974, 9975, 9976, 9978, 9979, 9980, 9981, 9982, 9983, 9984, 9985, 9987, 9988, 9989, 9990, 9992, 9993, 9995, 9996, 9997, 9999]
    representative:
      id: 9843
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.1133015319158574, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.3735620305912495, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.3781558893004275, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.39332006931875363, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.2441391856269686, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.7169212877110162, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.5750846728951178, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.181991770140515, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.3145020308029116, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.06467888577426012, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.16367380135020848, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.26998477115823283, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.9211945288227741, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.6199327534679067, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.7489665175807103, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.34030393664458947, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.4152812782987363, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.663855951252456, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.6661019941745473, enabled: true}
  - id: 195
    best_fitness: 0
    last_improved: 98
    created: 98
    members: [9904, 9912, 9927, 9941, 9951, 9956, 9962, 9986, 9991]
    representative:
      id: 9819
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.8871256860053764, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.6446166855674766, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.4955252943590623, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.7809782885821412, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.052985984582375245, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.146470919649349, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.181991770140515, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.15019405798959068, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.2498324974009345, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.43098037510066867, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.7323297108890086, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.2094368769276045, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.1313765274971415, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.4290932140909063, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.1290041980772208, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -2.0760015285431774, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.10300421327125098, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.04171837136887957, enabled: true}
  - id: 196
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9909, 9917, 9934, 9940, 9965, 9966, 9977, 9994, 9998]
    representative:
      id: 9909
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.8957867008262078, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.27548513026481114, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.416439808896228, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.5005917043413372, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.4763648993523542, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.13013150658964856, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.0811867769268233, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.939727932802188, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.8009906899367905, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.9554239194479505, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.08512856678087388, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.036022616646620376, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.9796695919022815, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.10356862891919372, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.151573189897382, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.5239357546782133, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.34232007009478027, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.44914857813224596, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.5953568070130356, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.448688263020911, enabled: true}
  - id: 197
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9939]
    representative:
      id: 9939
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.04807031227271996, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.3735620305912495, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.416439808896228, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.7210865402388978, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.6274465868273946, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.2610374378223088, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.4786397072667619, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.7144632502999309, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.351745598001025, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.2409060852806741, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.426000400324537, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.46286325959574204, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.6125407892754401, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.5721143544828324, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.026231373999024088, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.21567795444448734, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.023458585595232062, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.1729753531283503, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.3185417731610559, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.04171837136887957, enabled: true}
champion:
  fitness: 1.0183331697741278
  generation: 18
  genome:
    id: 1817
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.04807031227271996, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5031229565479071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.416439808896228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.010332833432384225, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7068248109681907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.27310333869664316, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.181991770140515, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9271898897455713, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6174467113058508, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.24216249442267046, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7323297108890086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10356862891919372, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1552834893513919, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7489665175807103, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.34030393664458947, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4152812782987363, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1652850688062799, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.04171837136887957, enabled: true}
history:
  - [0, 3.551924250010532e-242, 3.5519242500105316e-244, 0, 0, 27, 3, 6, 20, 0]
  - [1, 6.82664697018562e-153, 6.8266469701856206e-155, 6.792427972896672e-154, 0, 125, 4, 6, 20, 0]
  - [2, 2.13909674130899e-28, 2.13909674130899e-30, 2.1283743843581625e-29, 0, 209, 8, 6, 20.01, 0.01]
  - [3, 0.006562428811838166, 6.562429408638535e-05, 0.000652953421868746, 0, 302, 11, 6, 20, 0]
  - [4, 0.006562428811838166, 6.562428811838166e-05, 0.0006529534224685477, 0, 400, 6, 6, 20, 0]
  - [5, 0.006562428811838166, 6.562428811838166e-05, 0.0006529534224685477, 0, 500, 3, 6, 20, 0]
  - [6, 0.006562428811838166, 6.562428811838166e-05, 0.0006529534224685477, 0, 600, 1, 6, 20, 0]
  - [7, 0.006562428811838166, 6.562428811838166e-05, 0.0006529534224685477, 0, 700, 1, 6, 20, 0]
  - [8, 0.006562428811838166, 6.562430385365207e-05, 0.0006529534208871152, 0, 800, 4, 6, 20, 0]
  - [9, 0.006562428811838166, 6.562428811838166e-05, 0.0006529534224685477, 0, 900, 4, 6, 20.01, 0.01]
  - [10, 0.006562428811838166, 6.562428811838166e-05, 0.0006529534224685477, 0, 1000, 5, 6, 20, 0]
  - [11, 0.006562428811838166, 6.562428811838166e-05, 0.0006529534224685477, 0, 1100, 2, 6, 20, 0]
  - [12, 0.006562428811838166, 6.562428811838166e-05, 0.0006529534224685477, 0, 1200, 6, 6, 20, 0]
  - [13, 0.006562428811838166, 6.589578208041641e-05, 0.0006529317237702497, 0, 1300, 8, 6, 20, 0]
  - [14, 0.006562428811838166, 6.562428811838166e-05, 0.0006529534224685477, 0, 1400, 4, 6, 20, 0]
  - [15, 0.006562428811838166, 6.562428811838166e-05, 0.0006529534224685477, 0, 1500, 7, 6, 20.01, 0.01]
  - [16, 0.006562428811838166, 6.562428811838166e-05, 0.0006529534224685477, 0, 1600, 8, 6, 20, 0]
  - [17, 0.006562428811838166, 6.562428811838166e-05, 0.0006529534224685477, 0, 1700, 12, 6, 20.01, 0.01]
  - [18, 1.0183331697741278, 0.010314580273978042, 0.10131384500566622, 0, 1817, 3, 6, 20.01, 0.01]
  - [19, 1.0183331697741278, 0.010183360108845968, 0.10132286821639266, 0, 1900, 2, 6, 20.09, 0.09]
  - [20, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 2000, 5, 6, 20.14, 0.23]
  - [21, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 2100, 5, 6, 20.22, 0.31]
  - [22, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 2200, 5, 6, 19.97, 0.09]
  - [23, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 2300, 1, 6, 19.83, 0.01]
  - [24, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 2400, 2, 6, 19.91, 0.01]
  - [25, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 2500, 3, 6, 19.94, 0]
  - [26, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 2600, 5, 6, 19.93, 0]
  - [27, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 2700, 4, 6, 19.93, 0]
  - [28, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 2800, 7, 6, 19.92, 0]
  - [29, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 2900, 5, 6, 19.87, 0]
  - [30, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 3000, 5, 6, 19.88, 0]
  - [31, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 3100, 5, 6, 19.81, 0]
  - [32, 1.0183331697741278, 0.010183331698107461, 0.1013228710713853, 0, 3200, 6, 6, 20, 0]
  - [33, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 3300, 9, 6, 20, 0]
  - [34, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 3400, 13, 6, 20, 0]
  - [35, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 3500, 7, 6, 20, 0]
  - [36, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 3600, 5, 6, 20, 0]
  - [37, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 3700, 6, 6, 20, 0]
  - [38, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 3800, 6, 6, 20, 0]
  - [39, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 3900, 4, 6, 20, 0]
  - [40, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 4000, 7, 6, 20, 0]
  - [41, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 4100, 6, 6, 20, 0]
  - [42, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 4200, 7, 6, 20.01, 0.01]
  - [43, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 4300, 7, 6, 20, 0]
  - [44, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 4400, 10, 6, 20, 0]
  - [45, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 4500, 11, 6, 20, 0]
  - [46, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 4600, 10, 6, 20, 0]
  - [47, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 4700, 5, 6, 20, 0]
  - [48, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 4800, 3, 6, 20, 0]
  - [49, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 4900, 6, 6, 20, 0]
  - [50, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 5000, 7, 6, 20, 0]
  - [51, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 5100, 7, 6, 20, 0]
  - [52, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 5200, 8, 6, 20, 0]
  - [53, 1.0183331697741278, 0.010183540778704394, 0.10132285007934916, 0, 5300, 2, 6, 20, 0]
  - [54, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 5400, 2, 6, 20, 0]
  - [55, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 5500, 5, 6, 20, 0]
  - [56, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 5600, 3, 6, 20, 0]
  - [57, 1.0183331697741278, 0.01018333169851815, 0.10132287107134438, 0, 5700, 8, 6, 20, 0]
  - [58, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 5800, 6, 6, 20.01, 0.01]
  - [59, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 5900, 7, 6, 20, 0]
  - [60, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 6000, 8, 6, 20, 0]
  - [61, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 6100, 7, 6, 20, 0]
  - [62, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 6200, 6, 6, 20, 0]
  - [63, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 6300, 1, 6, 20, 0]
  - [64, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 6400, 5, 6, 20, 0]
  - [65, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 6500, 4, 6, 20, 0]
  - [66, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 6600, 3, 6, 20, 0]
  - [67, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 6700, 5, 6, 20, 0]
  - [68, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 6800, 4, 6, 20, 0]
  - [69, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 6900, 5, 6, 20, 0]
  - [70, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 7000, 10, 6, 20, 0]
  - [71, 1.0183331697741278, 0.010183331697741781, 0.10132287107142157, 0, 7100, 13, 6, 20, 0]
  - [72, 1.0183331697741278, 0.010183332459932581, 0.10132287099481917, 0, 7200, 9, 6, 20, 0]
  - [73, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 7300, 7, 6, 20, 0]
  - [74, 1.0183331697741278, 0.010183331697745393, 0.10132287107142192, 0, 7400, 10, 6, 20, 0]
  - [75, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 7500, 4, 6, 20, 0]
  - [76, 1.0183331697741278, 0.010308949443169122, 0.10131795492308852, 0, 7600, 5, 6, 20, 0]
  - [77, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 7700, 6, 6, 20, 0]
  - [78, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 7800, 6, 6, 20, 0]
  - [79, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 7900, 3, 6, 20, 0]
  - [80, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 8000, 6, 6, 20.01, 0.01]
  - [81, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 8100, 3, 6, 20, 0]
  - [82, 1.0183331697741278, 0.010183331717410373, 0.1013228710694447, 0, 8200, 5, 6, 20, 0]
  - [83, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 8300, 8, 6, 20, 0]
  - [84, 1.0183331697741278, 0.020366663395482557, 0.14256664376837802, 0, 8400, 6, 6, 20, 0]
  - [85, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 8500, 6, 6, 20, 0]
  - [86, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 8600, 3, 6, 20, 0]
  - [87, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 8700, 5, 6, 20, 0]
  - [88, 1.0183331697741278, 0.010245106005906012, 0.10131852671681023, 0, 8800, 6, 6, 20, 0]
  - [89, 1.0183331697741278, 0.010245106005906012, 0.10131852671681023, 0, 8900, 5, 6, 20, 0]
  - [90, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 9000, 10, 6, 20, 0]
  - [91, 1.0183331697741278, 0.010183540778704394, 0.10132285007934916, 0, 9100, 8, 6, 20, 0]
  - [92, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 9200, 7, 6, 20, 0]
  - [93, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 9300, 5, 6, 20, 0]
  - [94, 1.0183331697741278, 0.020366663395482557, 0.1425666437683779, 0, 9400, 6, 6, 20, 0]
  - [95, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 9500, 2, 6, 20, 0]
  - [96, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 9600, 6, 6, 20, 0]
  - [97, 1.0183331697741278, 0.010183761415975023, 0.10132282797331713, 0, 9700, 1, 6, 20, 0]
  - [98, 1.0183331697741278, 0.010183761415975023, 0.10132282797331713, 0, 9800, 2, 6, 20, 0]
# checksum fnv1a64 a05241ef21227ce3
