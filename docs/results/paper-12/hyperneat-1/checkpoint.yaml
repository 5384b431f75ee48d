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

rng: 688164116655577925 3993779348952944147 13166904328350495731 4489962258412241740 8258381643288343931 6351866162348070964 17966085770474984182 18185082509127164876 7196192323554614802 377343980983186281 4798340657813621318 7853417338120343950 16819446277123909350 9398254347482892127 1293362524781271046 8168481819158159911 16975773844786333249 9331789675902109987 10449770816019495321 16416483396681535015 2560972532453708039 9603815454868311266 14978057706972132674 3474636296414959831 196120246422146898 3430282864131161772 16586892879633179804 10482328711645958416 2883175772819215746 15663873037369788993 7834834069907629761 18058827527421018533 6701504436050906809 17616120775660539328 2144858621860718294 1564210938290001116 11385323016005488130 7494592896021040347 12459469191816894734 15404363026679843176 4749366799471725467 1079517543191576730 13575755227357187453 17284130235852200598 11862833346395583818 16809819564153064166 7224169553925003915 11290865306068763814 17904322743021265909 2478963033930965888 11851569722818043606 12788086962036928833 17654212243060806605 7064712946369573427 5275010392323564170 1722252096634649761 3537114956192119112 7645612131111775299 2044418659264409452 17730794786554039523 18374074844827101743 12386516782798170819 4492110505204181107 11313487430874021167 2738112169723007354 10902671882503336687 16763796800079709694 1255582248809486001 8705549139118830684 13490604196716238647 8943256751547406845 3564436202602035653 18191435725975193683 3990876726881030101 17670725056793555282 7173324854874567093 10153551941038177057 1003369523607962838 7837170123040529228 13605095078438266359 5250254887689989683 11451796470025807834 6948090259035140232 12643669590793606744 9981803624138798422 3042017363136568379 16925292238982901991 11731019989976297559 13051734644433200689 3846255639823421698 1766873439672362757 7807641893454698314 10858840433491299711 5149999860616218672 7545688444439466549 17580761962646844941 15005037002570145045 990722097586489398 10300765987204666169 4457274893072369535 7727915623189502860 15599725034452811411 4623854006196912401 6951447583659023918 11037224621248029755 15252396194207115216 13683289885511252464 15373030159373525252 4143738984125599881 18082006260286474039 12897186627390421537 17778488703960422068 293967103301097069 5458633164727285556 4020880552585702073 9423964331678340771 5802465800298892187 14087738550365512404 6355168452108067355 16794182144785895150 11902458762319262079 7274396404611210974 3288592415859489226 11993249712984047743 12559984721777982477 1151825355546706255 9382417424340203178 17624733442921699183 8411821990535978744 5056674273434558705 9111207975935882202 5269509496546063715 13443042790938358659 662380830006769505 8873652954747449436 3135678611184037906 13273671072286390044 12671510602798069993 6267895850287479247 2044290053683837120 13379193861139380374 4137077725722731429 7245624985422660510 15092556784353271568 13152874644360549271 9859576518654176167 16505001465184835546 6170711237289447487 12632150967751750474 16056820225143716319 7957795179189899159 6508683965640834680 1414784023185071638 5492389883140105034 641482407550362539 3641441613319541242 12120728105945211228 17156785173986544738 5500167920852231520 1033231415433940312 8298171275255343129 11095943662878378515 17833973539579706361 7221950107203151799 4791433017970012102 4984868223039281462 9257359052289389222 5140172011226698900 158289851601123622 14433078698042303171 2110358252065699831 10760458407166504180 8481254795514064263 5273290416997109808 25186439445819090 9326673429773864952 11773977469757469806 8938654980306012109 6530713165524018208 16160444296570776006 17640761178281936245 14961304889842166087 13837838316457962745 6693621283453694189 9230233519251701022 12195812156415666711 2130073191234170514 10618176116680605341 6219576741762268637 13854027271427298627 14393862422822554417 4148819600430029977 3356873159314883045 9531854461810700112 16061892768010923394 12668757338416487926 5818929351343119379 13765719694650553205 15689958752457343944 1517021271912544243 2261826765027842986 18085238900609434962 8660824123208709412 3996516115360239362 9319351809050313659 7482930263037826543 14778321349792233612 3533481600505327807 13380000241755007554 17263515340837110031 4140197599197911792 16280454459704428479 17299097037326208109 13200282358078479789 5705224742433280276 4018569826733534096 11492004822151904687 18216912583159036928 829739661712456192 6602148199314629126 12426935160276117008 6107543022065377415 18199513413547658911 4719824939546011052 5052471873941375389 34753350098580184 11259044057094695507 9539539847222107207 16044612056275229128 9561554704019777053 11515249702001080465 11488117958586599145 13848509397778560851 5001948696222610531 1827731403421896181 10891737794049460196 10141958909602310016 16380527937210527906 9204563083475009404 17818736315131959417 12975946292419017160 6085694369766738509 8404941615181960334 16660944210433928993 11116588967297568496 16793104094761238359 14069860705686614521 17104836788948731016 14327424706545924068 6756043571472745551 8690628373567855914 13697907332060054089 12103562224040900362 460136708315670444 8714378145649543469 3819783390605202145 7554188656265765685 9588449820348058882 15824117416119365079 9165237647056516886 15838211175966378876 13417606640768338982 1737905723799510502 9358242342721356441 657535900334245149 9439598590700695985 1007776061480425564 3276713078875052023 7092971720441219975 5387388123805145223 1451212122104198471 8155830477843789399 14386409551350516747 12135601766564479890 18126465602711165369 12084944952546996373 3279258254759307308 3503505940562963596 14962638938263413079 621161473363820696 6889423412511036714 9834235177954806055 17695118178460531793 16618369146494301913 11527342896567450179 6938063062819872261 11977538039069129164 17011376684078220698 11644122098129969974 3070278330097930357 11169293473063726874 6804640590006979292 3044861286129286783 2355835236617615179 3185360241323174247 8961401878764028179 5574361410080376932 13505974958954511007 5859767186612503870 18416714396316933136 5286856559515367731 17658607395524714035 4234117253301185777 12890618716382426950 6949407300237629950 6310640412445060901 4715498570895811719 1213362535105201728 16684443379027886998 8890984041760259011 16615769355452389425 10336279927966139825 62
next_genome_id: 10100
next_species_id: 27
threshold: 6
innovations:
  next_node: 11
  next_innovation: 18
  connections: [[0, 5, 0], [0, 6, 5], [0, 9, 14], [1, 5, 1], [1, 6, 6], [1, 7, 10], [2, 5, 2], [2, 6, 7], [2, 10, 16], [3, 5, 3], [3, 6, 8], [4, 5, 4], [4, 6, 9], [4, 8, 12], [7, 5, 11], [8, 6, 13], [9, 6, 15], [10, 6, 17]]
  splits: [[0, 6, 9], [1, 5, 7], [2, 6, 10], [4, 6, 8]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.019440223351726682, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.102254457807292, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.791646210773348, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06312465559900038, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.856204886599276, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5254077692285161, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1098004849453784, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.540941538329596, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5600189467586805, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.27802409885328483, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4176421404406791, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4467474219190275, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7708338640104107, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7616424574480565, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.415589678624524, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.34136849333535646, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1652193195926308, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.838866350033737, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6623298903453811, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.34784481399123784, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6843018201577136, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4467474219190275, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7708338640104107, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.726667499081749, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8395416610999309, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.23286128900041247, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1652193195926308, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.269375145207938, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9901272377348977, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.354962818642182, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3628019697393237, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.751850864450242, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8907486828402682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.740031974940226, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.415589678624524, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5254077692285161, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7259658679859786, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.173612898606748, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9308361065553896, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5804283317650913, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.22592776231056047, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2727277321802843, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.791646210773348, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06312465559900038, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.856204886599276, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3020563547814237, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1098004849453784, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.2646228700032474, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5600189467586805, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.27802409885328483, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8776247350448947, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.102254457807292, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.791646210773348, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06312465559900038, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.856204886599276, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5878579834207436, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.381886445614982, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.932257627002603, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5600189467586805, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.27802409885328483, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3628019697393237, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4957525675829145, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3977209780245837, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.740031974940226, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.588165926762363, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3220166124491226, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7259658679859786, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.173612898606748, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1977114225361002, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.13501760194603496, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4012393009164681, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4467474219190275, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2646142614205764, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.740031974940226, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1480536981784527, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4245689806211446, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.6993191065760915, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.999203097465922, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.402631173735471, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2971567419400127, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3628019697393237, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8792088905784812, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8631769065925373, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9000902255358645, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2455804896309024, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3220166124491226, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9112605367257194, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.604023078202678, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1977114225361002, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14351125898761047, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.019440223351726682, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.751850864450242, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.791646210773348, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.740031974940226, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.415589678624524, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2019194889923561, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1098004849453784, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.173612898606748, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6623298903453811, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.34784481399123784, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4176421404406791, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4467474219190275, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4752500391630834, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.203838923192607, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.26006793872097866, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.894912900941961, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9235908384580767, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.604023078202678, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3012074120795889, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3190073897462615, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0730490169724005, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.751850864450242, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8257802096602976, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7071741632931117, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6500648507230273, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.313836191880134, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7259658679859786, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.173612898606748, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.37226845823629523, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.3123679384657585, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.019440223351726682, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.567151984208805, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2484709997563205, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06312465559900038, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.1428478844251435, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9748599139337797, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1652193195926308, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.156329850308147, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9648195204339198, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5008653501085429, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4176421404406791, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.942404042355814, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.016207126905181335, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.203838923192607, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.4612029354554315, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6374315216147812, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7112033656848566, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.604023078202678, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8861882003317761, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3190073897462615, enabled: true}
  - id: 10014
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
      - {innovation: 0, source: 0, target: 5, weight: 0.4012393009164681, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4467474219190275, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.41771580951380216, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.203838923192607, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1480536981784527, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4245689806211446, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.6993191065760915, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.604023078202678, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3012074120795889, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5358296811731096, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0730490169724005, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2888218099735762, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7371352378302247, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06312465559900038, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6500648507230273, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8711046072315038, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0596300527615568, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.540941538329596, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4062552468767196, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.27802409885328483, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.028514565803706537, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4467474219190275, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4248532230112599, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8514793373275845, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.415589678624524, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5254077692285161, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.187208358633862, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.525324048265032, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3012074120795889, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.34784481399123784, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4176421404406791, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.751850864450242, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.13465718053131703, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.203838923192607, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9501648396696271, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.760354112415697, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7259658679859786, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.604023078202678, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3012074120795889, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9544282353287599, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16407954035208977, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9336555410885736, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7708338640104107, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.080368799836718, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 7.806822485185661, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.23286128900041247, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1652193195926308, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.269375145207938, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4865649122498634, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.806423980118956, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.028514565803706537, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4467474219190275, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7371352378302247, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7616424574480565, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.053732865784911, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.21298693139510116, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.4819428159962746, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.269375145207938, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3012074120795889, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6294068078358164, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.019440223351726682, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.102254457807292, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.791646210773348, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4415394061964649, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.856204886599276, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5254077692285161, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1396807339048642, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.540941538329596, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5600189467586805, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.15219239996685652, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.028514565803706537, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6540321706809108, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7371352378302247, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.740031974940226, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.415589678624524, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0314102094702844, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7259658679859786, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.173612898606748, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6623298903453811, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7811263604939216, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5962603397326888, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9308899523230707, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8335814044610846, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8576682966877205, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.55869521897524, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0746246886763862, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.014399604817801, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.595744996034601, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9300612929664581, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.29974939910365855, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4176421404406791, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4396429372312636, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7708338640104107, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.080368799836718, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8353023707797682, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.894912900941961, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9235908384580767, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.269375145207938, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3012074120795889, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3190073897462615, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9545098837630361, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4467474219190275, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2646142614205764, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.740031974940226, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.244104281644197, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5254077692285161, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7259658679859786, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.173612898606748, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.402631173735471, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5358296811731096, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0730490169724005, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4467474219190275, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7371352378302247, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6537259557519168, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6500648507230273, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.23976765160908964, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0596300527615568, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.269375145207938, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3012074120795889, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7811263604939216, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0980230459234742, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.102254457807292, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.791646210773348, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06312465559900038, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.856204886599276, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5254077692285161, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5241640674567165, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.540941538329596, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5600189467586805, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.27802409885328483, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4012393009164681, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4283746104748918, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2646142614205764, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1770457925495554, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.4612029354554315, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.047966476105373, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.6993191065760915, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.999203097465922, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1177446794828862, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6802968126773039, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4176421404406791, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5823515489347264, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.529533968143856, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.080368799836718, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.415589678624524, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.23286128900041247, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7259658679859786, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.214126855715155, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3953833279809786, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.34784481399123784, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4176421404406791, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4467474219190275, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7931174056523669, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1150822295397673, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.573903657908165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6848101316714068, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9235908384580767, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.269375145207938, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3012074120795889, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.15730918369363794, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0730490169724005, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4467474219190275, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7371352378302247, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.080368799836718, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3407402975783063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9818056503998756, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.4819428159962746, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.911323577682423, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.32289323040436724, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6294068078358164, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2966625532085271, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6820909191434432, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.093389507775701, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.05190036385022445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 8, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.290139324693701, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.46073513187426474, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -8, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3953833279809786, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4423351514829643, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.20325719120797223, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3808120246523283, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.81996940658124, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5865267646129588, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 7.448378198051447, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.34608600308042003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3911995203719102, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.860404058919281, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9252164738782638, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.548238083285528, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.03449798625424852, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1807040233209956, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.590755303250127, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.05190036385022445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.07063161623811087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.290139324693701, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.46073513187426474, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7805688407130471, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3953833279809786, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5665616981859689, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.30878722408848414, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8951419732646397, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.81996940658124, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.05190036385022445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 7.064055922664178, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.138979333819649, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3911995203719102, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.936310910142449, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6654388539667797, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.07553155399228195, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2191953158810812, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8951419732646397, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7708338640104107, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3256409584743764, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 7.064055922664178, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.04234925924519056, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6064594772778817, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -8, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5748580631514861, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.07553155399228195, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.08547823849148914, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.396434346636168, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.093389507775701, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.05190036385022445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 6.808667378601058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.34608600308042003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.46073513187426474, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7142156581758203, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3953833279809786, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8819332333389792, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2966625532085271, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6820909191434432, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.81996940658124, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.05190036385022445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 8, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4091964125383975, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3911995203719102, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -8, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3953833279809786, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4423351514829643, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2966625532085271, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6820909191434432, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.093389507775701, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.05190036385022445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 7.720734868861476, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.35082853832918476, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.46073513187426474, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -8, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.338059375804173, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4423351514829643, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.03449798625424852, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6315352680932842, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.590755303250127, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.05190036385022445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 6.603061146361427, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.23286128900041247, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3911995203719102, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.40189125223704786, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.664118680885882, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5068386019709713, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5036881438606559, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8951419732646397, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7944962286703405, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06312465559900038, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 7.448378198051447, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.49481719997288265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7683218016382809, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.563799989175282, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2492411012476643, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8389550811632661, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2191953158810812, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0453239565537387, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.590755303250127, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7251091777823333, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 7.448378198051447, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.23286128900041247, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.20053451812576456, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7805688407130471, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.664118680885882, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5068386019709713, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2966625532085271, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6820909191434432, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7451638126788933, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.05190036385022445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 8, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.290139324693701, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.46073513187426474, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -8, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3953833279809786, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4423351514829643, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.20325719120797223, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.396434346636168, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9632406744531465, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1015247362944374, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 6.808667378601058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.34608600308042003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3911995203719102, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7142156581758203, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.664118680885882, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3997346476101321, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2191953158810812, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.23326770049907286, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7708338640104107, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3256409584743764, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 7.448378198051447, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.49095479512934315, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0206488825240747, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.173612898606748, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1977114225361002, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1438013645137146, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2966625532085271, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6820909191434432, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8184398081980242, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.05190036385022445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 8, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.290139324693701, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.46073513187426474, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -8, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8934546721494243, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4423351514829643, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.30878722408848414, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7640817498561074, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.81996940658124, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.05190036385022445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 7.064055922664178, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18386570604767477, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.46073513187426474, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -8, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.535197639199852, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.08554532159515763, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.44598516366088, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4467474219190275, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5356153330973831, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.740031974940226, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.917383662249705, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.42205213007125203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.048988618422156, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.394044947556413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3012074120795889, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1322996019299943, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.44598516366088, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4467474219190275, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8038350070366078, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.740031974940226, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 6.201579573935584, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5866845485804417, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.048988618422156, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.394044947556413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3012074120795889, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1322996019299943, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0235847264630316, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5714417597332684, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5356153330973831, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.740031974940226, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.917383662249705, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.42205213007125203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.048988618422156, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.394044947556413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6372589190522292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1322996019299943, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.44598516366088, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5714417597332684, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14009253379044073, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.282096476389408, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.544816760772979, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6374315216147812, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.048988618422156, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.394044947556413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6372589190522292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4312514723352564, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0018187027700160563, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4467474219190275, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14009253379044073, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.066694288857874, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.575455531680828, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.07406473101945255, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.048988618422156, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.394044947556413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3012074120795889, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1322996019299943, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0967832311345709, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4910676160719203, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5356153330973831, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.473146383383268, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.917383662249705, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.42205213007125203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.048988618422156, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.394044947556413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.37765405517150585, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.526615142259356, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.44598516366088, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3723810334725814, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5356153330973831, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.740031974940226, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.917383662249705, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7901149585473104, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.048988618422156, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.394044947556413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3012074120795889, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1322996019299943, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.44598516366088, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6099310506155673, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5356153330973831, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2570006699441074, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.06504034791418, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.23508490733349952, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.358959514298375, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.32564484673507, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2620867046332815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4312514723352564, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.172002608186404, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5714417597332684, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5014128233720675, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4926119414400796, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.575455531680828, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6374315216147812, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.8827945475718266, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.979649356355757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3012074120795889, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1322996019299943, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.44598516366088, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9319436600685476, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.32479566401397814, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5963349521088332, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.575455531680828, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6374315216147812, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.048988618422156, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.394044947556413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0389921033511182, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4312514723352564, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.44598516366088, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4467474219190275, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5356153330973831, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.937056186531104, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.477357727376044, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20442450212394786, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1967646060003172, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.167420227065183, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7016915300210975, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1322996019299943, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.44598516366088, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4467474219190275, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5356153330973831, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.740031974940226, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.917383662249705, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1740626229606838, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2747833318121078, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.394044947556413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3012074120795889, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1322996019299943, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.44598516366088, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4467474219190275, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7043085851669065, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.740031974940226, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.575455531680828, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.520956815941681, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0985338943292082, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.921862876105135, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3012074120795889, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1322996019299943, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0129463178455382, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4467474219190275, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5356153330973831, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.740031974940226, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.575455531680828, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.42205213007125203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.048988618422156, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.394044947556413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6372589190522292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4312514723352564, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.44598516366088, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4467474219190275, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09131998717405432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.740031974940226, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.917383662249705, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6374315216147812, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.048988618422156, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.657345781000086, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6372589190522292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1322996019299943, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.44598516366088, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4467474219190275, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8549427480588757, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.740031974940226, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 6.086265279889603, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.42205213007125203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.048988618422156, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.394044947556413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3012074120795889, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1322996019299943, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.44598516366088, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4467474219190275, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5356153330973831, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.740031974940226, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.917383662249705, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.26087706603377203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.048988618422156, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.394044947556413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3012074120795889, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1322996019299943, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.44598516366088, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4467474219190275, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9207689082904621, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.740031974940226, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.296548047191076, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.42205213007125203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.048988618422156, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.394044947556413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3012074120795889, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1322996019299943, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.44598516366088, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7287283751134506, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14009253379044073, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.740031974940226, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.9964131924299364, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6517102214254343, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.048988618422156, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.79335212255856, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6372589190522292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.272385359342165, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9633832401491795, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9160072568691611, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5356153330973831, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.740031974940226, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.917383662249705, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.118226246227156, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.048988618422156, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.394044947556413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3012074120795889, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1322996019299943, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.44598516366088, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5714417597332684, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9424323476055287, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.740031974940226, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.575455531680828, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6374315216147812, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.048988618422156, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.484644144400541, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6372589190522292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4312514723352564, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.44598516366088, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7155044332768323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5356153330973831, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.300626770921186, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.917383662249705, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.42205213007125203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.048988618422156, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.394044947556413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.29957025347911137, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1322996019299943, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.44598516366088, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0557876947092784, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.21347445725087938, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.910255010638095, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.575455531680828, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6374315216147812, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.048988618422156, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.504240723915088, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6372589190522292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8766425032639968, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0199195909584384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4467474219190275, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14009253379044073, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.740031974940226, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.917383662249705, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2607017629160349, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2034705998220894, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.180578478624156, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3012074120795889, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1322996019299943, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.44598516366088, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5714417597332684, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2644276108942574, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.740031974940226, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.575455531680828, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3760620945616369, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.668074025575568, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.394044947556413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6372589190522292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4312514723352564, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.44598516366088, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4467474219190275, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5356153330973831, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.740031974940226, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 6.609203730687954, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.025670544013162044, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.048988618422156, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.394044947556413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9198375195559065, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4855897730424019, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.013024981954479875, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5714417597332684, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14009253379044073, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.313259494368539, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.214236061792894, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.42205213007125203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3880307023703098, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.394044947556413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.02606580550672377, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5626123294096299, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.44598516366088, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4467474219190275, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5356153330973831, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.740031974940226, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.917383662249705, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7839429770213977, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1640443650396528, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.394044947556413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3012074120795889, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1322996019299943, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.44598516366088, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4467474219190275, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14009253379044073, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.740031974940226, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.575455531680828, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1668610663260678, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.048988618422156, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.394044947556413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3012074120795889, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4849003665089275, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.44598516366088, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5714417597332684, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14009253379044073, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.4122106578894167, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.575455531680828, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6374315216147812, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.048988618422156, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.394044947556413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6372589190522292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24405514184217839, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0587201653515166, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4467474219190275, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5356153330973831, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.740031974940226, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.917383662249705, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.15572975379722825, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.048988618422156, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.394044947556413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5597687380957383, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6938275655151811, enabled: true}
  - id: 10078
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
      - {innovation: 0, source: 0, target: 5, weight: 1.44598516366088, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3535191003578368, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14009253379044073, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7644433216589022, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.7444898026690474, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3022031953051149, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.280389866511281, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.394044947556413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6372589190522292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1322996019299943, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.44598516366088, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4467474219190275, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.461889621785063, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.282711335353473, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.575455531680828, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5321576548476354, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.5972902436531573, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.0029660874952970318, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.962844850245012, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4312514723352564, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.44598516366088, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5714417597332684, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.45363471069808897, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.740031974940226, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.356877738838756, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6374315216147812, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.048988618422156, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.394044947556413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6372589190522292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4312514723352564, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.44598516366088, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5714417597332684, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14009253379044073, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.740031974940226, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.575455531680828, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.413129173002232, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.048988618422156, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.394044947556413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6372589190522292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4312514723352564, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.44598516366088, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3669519785832542, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14009253379044073, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1429300041324177, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.575455531680828, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.42205213007125203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.048988618422156, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.563847697225514, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8188751774162609, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1322996019299943, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.44598516366088, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5714417597332684, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14009253379044073, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.740031974940226, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.353343638099514, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6374315216147812, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.048988618422156, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6964697936011743, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6372589190522292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0089853475655324, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2608867320431014, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4467474219190275, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1268134943757193, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6315385214770115, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.917383662249705, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8045752460692734, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.048988618422156, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.394044947556413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3012074120795889, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8149905313063461, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.65199489483261, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7593060507638894, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5813935184161477, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.740031974940226, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.575455531680828, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.42205213007125203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.048988618422156, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.895534081199332, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.45823973286641917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4312514723352564, enabled: true}
  - id: 10086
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
      - {innovation: 0, source: 0, target: 5, weight: 1.1284425238996267, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5714417597332684, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5356153330973831, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.740031974940226, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.917383662249705, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6374315216147812, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.048988618422156, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.394044947556413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3012074120795889, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4312514723352564, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.44598516366088, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2643115339158935, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5796440053954239, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.740031974940226, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.917383662249705, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.42205213007125203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.048988618422156, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.926308900129163, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.27646995541015446, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1322996019299943, enabled: true}
  - id: 10088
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
      - {innovation: 0, source: 0, target: 5, weight: 1.6478054674143474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4467474219190275, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5356153330973831, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.740031974940226, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.575455531680828, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.42205213007125203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.048988618422156, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.394044947556413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6372589190522292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1322996019299943, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.44598516366088, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5714417597332684, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14009253379044073, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.740031974940226, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.575455531680828, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6374315216147812, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.048988618422156, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.394044947556413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6372589190522292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3905178997529108, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.44598516366088, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.466379710800839, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14009253379044073, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.740031974940226, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.575455531680828, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6374315216147812, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.048988618422156, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.394044947556413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6372589190522292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4312514723352564, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.44598516366088, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4467474219190275, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5356153330973831, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.6508869135316697, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.917383662249705, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.42205213007125203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.048988618422156, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.078173023759183, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3012074120795889, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1322996019299943, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9743964879877585, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5714417597332684, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14009253379044073, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.740031974940226, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.575455531680828, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.42205213007125203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.048988618422156, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.394044947556413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3012074120795889, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4312514723352564, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6936286393537938, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4467474219190275, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14009253379044073, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.740031974940226, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9118950477111203, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.954694930285086, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.048988618422156, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.394044947556413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3012074120795889, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4242700330165113, enabled: true}
  - id: 10094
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
      - {innovation: 0, source: 0, target: 5, weight: 1.44598516366088, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.037023417173755, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08576858901431755, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.740031974940226, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.575455531680828, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6374315216147812, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.048988618422156, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.130261964978714, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6372589190522292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.19340365056605902, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.44598516366088, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8009704752209348, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14009253379044073, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.740031974940226, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.11183828591111933, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6374315216147812, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.048988618422156, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.394044947556413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6372589190522292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4312514723352564, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.44598516366088, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5714417597332684, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14009253379044073, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.740031974940226, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.575455531680828, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6374315216147812, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.048988618422156, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.105495582402528, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9996315551657484, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4312514723352564, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.44598516366088, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3331793996370047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14009253379044073, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.740031974940226, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.228382029506044, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7094518799003429, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9321667227985575, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.394044947556413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6372589190522292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4312514723352564, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0489029784399304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4467474219190275, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5356153330973831, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.740031974940226, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.575455531680828, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.42205213007125203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.9408807043291474, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.394044947556413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8674726267047158, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1322996019299943, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.44598516366088, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5714417597332684, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14009253379044073, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.740031974940226, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.575455531680828, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6374315216147812, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.734258180039991, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.394044947556413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6372589190522292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4312514723352564, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 3
    created: 0
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10034, 10035, 10040, 10042, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9923
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.23644901791996586, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.569605713536945, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.813972094998253, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.06312465559900038, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 4.573903657908165, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.124716464994862, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.5241640674567165, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -6.394044947556413, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.092974334039945, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.27802409885328483, enabled: true}
  - id: 22
    best_fitness: 10
    last_improved: 97
    created: 94
    members: [10031, 10032, 10033, 10036, 10037, 10038, 10039, 10041, 10043]
    representative:
      id: 9981
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.20325719120797223, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.9266025425664155, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.6741230238261648, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.27246986223415104, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 6.603061146361427, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.23286128900041247, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.3911995203719102, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.6309949620010307, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.664118680885882, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.5068386019709713, enabled: true}
  - id: 23
    best_fitness: 10
    last_improved: 99
    created: 97
    members: [10093]
    representative:
      id: 9963
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.019440223351726682, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.0247168124513246, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.039408021296950646, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.740031974940226, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 4.573903657908165, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.794907899318821, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.7259658679859786, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -7.291494533862956, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.4588994659120544, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.15730918369363794, enabled: true}
champion:
  fitness: 10
  generation: 3
  genome:
    id: 317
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
      - {innovation: 0, source: 0, target: 5, weight: -0.272618746139762, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.02556935078904, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0082134764681616, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.44325988241058073, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8225251261414397, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.32573872838540546, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5481616347895009, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2502301106244567, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.45561716691866455, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1163313914839143, enabled: true}
history:
  - [0, 4.031207231365423, 0.05267276434467016, 0.4091144956442537, 0, 41, 1, 6, 10, 0]
  - [1, 4.031207231365423, 0.11737255110553571, 0.4831328075002554, 0, 100, 1, 6, 10, 0]
  - [2, 6.8944047585786175, 0.5802120370856375, 1.3559053474238352, 0, 277, 1, 6, 10, 0]
  - [3, 10, 0.9432758076742739, 1.7386357028283972, 0, 317, 1, 6, 10, 0]
  - [4, 10, 1.852548391141048, 2.4939626424972543, 0, 400, 1, 6, 10, 0]
  - [5, 10, 1.4987039222874574, 2.1801639761738745, 0, 500, 1, 6, 10, 0]
  - [6, 10, 1.4337569909791832, 2.4490035309453875, 0, 600, 1, 6, 10, 0]
  - [7, 10, 1.9117171330602818, 2.814335724294042, 0, 700, 1, 6, 10, 0]
  - [8, 10, 1.8065046993975582, 2.8765385334298306, 0, 800, 2, 6, 10, 0]
  - [9, 10, 2.086710724814656, 2.998040079487087, 0, 900, 2, 6, 10, 0]
  - [10, 10, 2.2275493327638642, 2.341230163874709, 0, 1000, 1, 6, 10, 0]
  - [11, 10, 2.062815234904347, 2.7439322309635577, 0, 1100, 2, 6, 10, 0]
  - [12, 10, 2.335625478128453, 2.8306788734017694, 0, 1200, 1, 6, 10, 0]
  - [13, 10, 1.74885765375681, 2.4615228754199143, 0, 1300, 2, 6, 10, 0]
  - [14, 10, 2.8031295789870336, 3.238546350254119, 0, 1400, 2, 6, 10, 0]
  - [15, 10, 2.7753382714752646, 3.5723117325988403, 0, 1500, 2, 6, 10, 0]
  - [16, 10, 2.8956431448482385, 3.179738053580727, 0, 1600, 1, 6, 10, 0]
  - [17, 10, 2.2589912062961814, 3.0754946180873644, 0, 1700, 1, 6, 10, 0]
  - [18, 10, 2.619770120046815, 3.047428256507446, 0, 1800, 1, 6, 10, 0]
  - [19, 10, 2.6453233030406165, 3.269349285671971, 0, 1900, 2, 6, 10, 0]
  - [20, 10, 3.6368569864093514, 4.254893098888476, 0, 2000, 1, 6, 10, 0]
  - [21, 10, 3.4792054271470305, 4.137397696250293, 0, 2100, 1, 6, 10, 0]
  - [22, 10, 3.263557103307546, 4.3180020615316685, 0, 2200, 2, 6, 10, 0]
  - [23, 10, 3.3093206143152396, 4.218345263570095, 0, 2300, 1, 6, 10, 0]
  - [24, 10, 4.253180483170598, 4.3975725964455945, 0, 2400, 1, 6, 10, 0]
  - [25, 10, 4.497165224873971, 4.5434915286488735, 0, 2500, 1, 6, 10.01, 0.01]
  - [26, 10, 2.9104274898857483, 4.100679353150326, 0, 2600, 2, 6, 10, 0]
  - [27, 10, 3.3518964258443615, 4.3264913752496525, 0, 2700, 2, 6, 10, 0]
  - [28, 10, 2.486949935408006, 3.8033115571219227, 0, 2800, 2, 6, 10, 0]
  - [29, 10, 3.512374633330325, 4.455604042758412, 0, 2900, 2, 6, 10, 0]
  - [30, 10, 3.5426009024242813, 4.443370599374765, 0, 3000, 1, 6, 10, 0]
  - [31, 10, 3.2318110560017645, 4.2181157464309695, 0, 3100, 2, 6, 10, 0]
  - [32, 10, 3.053731028003351, 4.090110857521395, 0, 3200, 2, 6, 10, 0]
  - [33, 10, 2.71566205090847, 4.06381409678462, 0, 3300, 2, 6, 10, 0]
  - [34, 10, 2.5866012530833653, 3.771908350225507, 0, 3400, 2, 6, 10, 0]
  - [35, 10, 2.782667452335853, 4.162079048124659, 0, 3500, 1, 6, 10, 0]
  - [36, 10, 3.3722255378693227, 4.242713013295803, 0, 3600, 2, 6, 10, 0]
  - [37, 10, 3.8139145341589007, 4.404867688580202, 0, 3700, 1, 6, 10, 0]
  - [38, 10, 4.684273211592669, 4.47187875512123, 0, 3800, 1, 6, 10, 0]
  - [39, 10, 5.31627915722267, 4.560333061234775, 0, 3900, 1, 6, 10, 0]
  - [40, 10, 4.290487990457574, 4.659315530610665, 0, 4000, 1, 6, 10, 0]
  - [41, 10, 5.256545313524205, 4.6097209163325505, 0, 4100, 1, 6, 10, 0]
  - [42, 10, 5.508060380219014, 4.537566330776893, 0, 4200, 1, 6, 10, 0]
  - [43, 10, 5.277522201313891, 4.668435260495215, 0, 4300, 1, 6, 10.01, 0.01]
  - [44, 10, 5.122924602515699, 4.576862259718977, 0, 4400, 1, 6, 10, 0]
  - [45, 10, 4.862545296328732, 4.644250498097585, 0, 4500, 1, 6, 10, 0]
  - [46, 10, 4.082569269808897, 4.568706713739254, 0, 4600, 1, 6, 10, 0]
  - [47, 10, 5.047860708272734, 4.454775679845429, 0, 4700, 1, 6, 10, 0]
  - [48, 10, 5.218214202106271, 4.489648046586946, 0, 4800, 1, 6, 10.01, 0.01]
  - [49, 10, 6.140474084279821, 4.375099362675326, 0, 4900, 1, 6, 10, 0]
  - [50, 10, 4.80419078184634, 4.534016011953352, 0, 5000, 2, 6, 10, 0]
  - [51, 10, 5.19358902947091, 4.64392036426644, 0, 5100, 3, 6, 10, 0]
  - [52, 10, 5.498782330805852, 4.437743635149764, 0, 5200, 3, 6, 10, 0]
  - [53, 10, 5.973985906170237, 4.42073434116774, 0, 5300, 2, 6, 10, 0]
  - [54, 10, 5.762178120947242, 4.569424804256238, 0, 5400, 2, 6, 10, 0]
  - [55, 10, 4.574020877246747, 4.57739190370857, 0, 5500, 1, 6, 10, 0]
  - [56, 10, 5.111924472722988, 4.49219514054893, 0, 5600, 1, 6, 10, 0]
  - [57, 10, 5.151213633296854, 4.539984717256035, 0, 5700, 1, 6, 10, 0]
  - [58, 10, 5.41630054127797, 4.585535486741605, 0, 5800, 1, 6, 10, 0]
  - [59, 10, 5.721428439413506, 4.512088134157632, 0, 5900, 1, 6, 10, 0]
  - [60, 10, 5.551826398840418, 4.531756177995039, 0, 6000, 1, 6, 10, 0]
  - [61, 10, 5.039935084507384, 4.654617547225065, 0, 6100, 1, 6, 10, 0]
  - [62, 10, 4.9243279133612745, 4.557490607471503, 0, 6200, 2, 6, 10, 0]
  - [63, 10, 4.763394787191949, 4.522559849653042, 0, 6300, 1, 6, 10, 0]
  - [64, 10, 4.708375865424223, 4.615200446033149, 0, 6400, 1, 6, 10, 0]
  - [65, 10, 4.6033081180945965, 4.6091200925484, 0, 6500, 1, 6, 10.01, 0.01]
  - [66, 10, 5.392280312206368, 4.732372897974478, 0, 6600, 1, 6, 10.03, 0.04]
  - [67, 10, 4.455030193287581, 4.550853043959161, 0, 6700, 1, 6, 10.05, 0.05]
  - [68, 10, 5.050290637646625, 4.549698210310593, 0, 6800, 1, 6, 10.16, 0.15]
  - [69, 10, 4.778814063578921, 4.6437710918167765, 0, 6900, 1, 6, 9.97, 0.09]
  - [70, 10, 5.0686594580268975, 4.5854160260338945, 0, 7000, 1, 6, 10.05, 0.08]
  - [71, 10, 5.054019917384895, 4.585927571665945, 0, 7100, 1, 6, 10.11, 0.1]
  - [72, 10, 5.671879132536397, 4.541402124032469, 0, 7200, 1, 6, 10.06, 0.08]
  - [73, 10, 5.260859504577658, 4.598580169670913, 0, 7300, 1, 6, 10, 0.02]
  - [74, 10, 5.632923158059765, 4.296353987083234, 0, 7400, 1, 6, 10, 0]
  - [75, 10, 5.575145395439462, 4.521951296655744, 0, 7500, 1, 6, 10.01, 0.01]
  - [76, 10, 5.0939733798664655, 4.706632228701377, 0, 7600, 1, 6, 10, 0]
  - [77, 10, 5.335160053845876, 4.639698576703889, 0, 7700, 1, 6, 10, 0]
  - [78, 10, 6.25597852613317, 4.4191583995997785, 0, 7800, 1, 6, 10, 0]
  - [79, 10, 5.23958110111555, 4.502839044168037, 0, 7900, 1, 6, 10, 0]
  - [80, 10, 5.823890978581502, 4.576706089978972, 0, 8000, 1, 6, 10, 0]
  - [81, 10, 4.9509534249281915, 4.469190910061997, 0, 8100, 1, 6, 10, 0]
  - [82, 10, 6.134567313153143, 4.508960143092566, 0, 8200, 2, 6, 10, 0]
  - [83, 10, 5.715846661078785, 4.467261842661274, 0, 8300, 3, 6, 10, 0]
  - [84, 10, 5.138499108866673, 4.45939754554554, 0, 8400, 2, 6, 10, 0]
  - [85, 10, 5.083861113286681, 4.642051541502212, 0, 8500, 3, 6, 10, 0]
  - [86, 10, 4.49748398157564, 4.237333611008673, 0, 8600, 3, 6, 10.01, 0.01]
  - [87, 10, 5.025506067945374, 4.594403860807308, 0, 8700, 3, 6, 10, 0]
  - [88, 10, 4.228829196985579, 4.130620392361092, 0, 8800, 3, 6, 10, 0]
  - [89, 10, 4.995905775205234, 4.569227437704557, 0, 8900, 1, 6, 10, 0]
  - [90, 10, 5.524483382465003, 4.616289714971101, 0, 9000, 2, 6, 10, 0]
  - [91, 10, 6.528331598827446, 4.427985693770538, 0, 9100, 2, 6, 10, 0]
  - [92, 10, 5.266184469027463, 4.427862864756911, 0, 9200, 3, 6, 10, 0]
  - [93, 10, 6.623891276349109, 4.3258107404799775, 0, 9300, 2, 6, 10, 0]
  - [94, 10, 4.802241998978866, 4.748191539693669, 0, 9400, 3, 6, 10, 0]
  - [95, 10, 4.514337837842928, 4.581283374544233, 0, 9500, 3, 6, 10, 0]
  - [96, 10, 4.420130159690709, 4.316776640380892, 0, 9600, 2, 6, 10, 0]
  - [97, 10, 5.841771719197416, 4.395342451021688, 0, 9700, 4, 6, 10, 0]
  - [98, 10, 5.101360877890324, 4.321216998410755, 0, 9800, 4, 6, 10, 0]
  - [99, 10, 3.7449582197892557, 4.012888730832207, 0, 9900, 5, 6, 10, 0]
# checksum 2c0a6960eb445a40
