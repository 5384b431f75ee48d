taugait_checkpoint: 1
generation: 95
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

rng: 3325568062295611285 3420653715116955319 6552935079268035130 7715026632067736192 7576032145992028726 7011232345145470232 10119143548773343991 14052547839719044656 1505347457865742780 11274079231989300380 11822608885156158532 18078948079017442011 10290398055120855860 16815535613572207713 1492629836443926871 12918717898801096029 961432198303609440 3176628445927634342 8868002937653661934 14071012424858691005 313513665905164034 15289860083778155098 18092890714445548369 15597480446214159970 5598609221393447055 16732701993395103181 15287233923198354538 15234043427850833142 12781642666274810826 8994157863188218600 6636471301145534468 4713679785357620182 10112755956778560765 10628731291785101749 4349878013767716704 771053342405486494 2386272182747521399 16126062360724299649 5399650887836401916 14498532163447104220 13121387956161927322 12694405243249467814 2444706474998679906 3281357598933448923 2316078782230198480 17899032230137599640 15124382233677275940 17057912596669248628 3653570470269886816 7891376475321771923 11661228598141336217 11882811190992036054 1505160030380568462 1521391849038857204 4114954155692885178 5546414584020605462 3811661366632834043 15634739651744733376 2098101631035989182 15752504666836732498 1205374746232840748 13352602777155095121 13976678039501328719 18299478758303989106 12506536307000143718 10262837862460248966 11711961668679180712 11058193900174327477 15417113671918025439 1227567775135166521 15925674872840756125 12975301794792530535 15765634074816119145 4771033613257111167 16292816811994224098 5086488663795094888 10413739042434088751 16077428258386158552 6030642244131575899 12335467435474702609 7973773960605030270 1972214912430712391 7024852667302720440 4092564135218810529 17660100037806176069 16549727491099592916 14074808490916391692 10888199980110377815 17403880607555845608 7715885284272077777 7528607988089231277 16310084829301926030 14826284343295689395 16552480321903163938 16422492754506972070 17704506227029396835 10058886906413333711 8278696252661750679 6713686648266652950 1231858108792306687 18377852310670132207 15436848020089801609 18205806527105871852 6498855209324111799 9258529106802189775 3755422763063948740 878289719981112468 10953379575428761293 9023734425141150368 14767801606258046453 17462778645196916299 17824794100906075773 10093124370463708406 15612961482249310569 8671914473291989040 8232258218925823679 6805152315234670237 13660940795049387140 558397361383009760 11585404005862843496 7660028114669770692 4802241012588365412 4403992173001713519 5706572246333218379 9675610697959458419 13508045220394986386 4509063219132783856 10960297725798654855 145485340241644387 10968147204001546602 11540450280568462633 4049830627695496095 14943933271342232681 8489011151907773628 18079728105627779904 14893868804518486775 10013413116192500716 769702655437438975 6363369958411266963 16081693203973056139 14298981010132558061 8439995339643950301 6541056250407809483 3597770209942260583 17003277436128894246 1882578695891006762 1386472656855183125 12278016482379567619 6401673702208009913 14310784303689155930 5984887417548609176 12142009987984683209 9803915919072078792 8623729060328600677 9840375149233570897 17191140516741926052 10029416054439824117 3803493731921975876 2910399030572343968 12432850154220100683 372217167977947856 2828682118991809416 5460449456666452337 12529658322782173590 840083900680984626 16426229203799164847 464117301094801371 5358870227109099530 7402222337959439172 16572712009583758464 2892230574677373088 8238700967240479952 16838820805985314355 1590392901607474791 9086818087335514959 14785149851371156874 6737645724479278724 266765066744801184 8924424059267393673 725119538161263232 15334289648447891616 15850750393694271296 4324276017359337950 14926088505285076443 12238930794163480651 10714901371521171806 287353314218651232 1474697114667716799 14153676770040986552 6387546486882172695 12287029741025380610 17035626560118812954 6941513742493568354 18431610797493428593 4029915133538505546 8612919362138542558 8200957299216557359 8303196733355355029 11327380174034264599 11422029902350680739 13183942401386614009 15133883003647137213 15040423703910476356 17719244197142883577 9471108126213622158 7239748175643512755 14616193070330197573 4360731550610400178 13121403216812345718 2004204616886072951 15897172337344736143 14182544537875777644 9750755819669363454 2131647683000770972 2963028275656342334 1701644163179896531 7441168964067889556 9030681303001346503 14564852858555377073 13822287069618269817 7282502270059990310 1528032670697872422 15515072527663053856 2360752199784676530 17754191543998093210 16236191172747934638 8221852721191566192 1148540081861065338 442180133858346429 10590312618730749812 14488221881190874631 1589890098665580552 9069262982608790732 1079739102533036613 17944998571580643845 13691197003451251783 16929910473830740874 4385820923141431918 8842278697771693468 6270441366495571812 5029754074940610834 15589455306729169217 3442622160608996994 4396018702238031357 18213002782877500412 8087935486205914340 16107869324661131582 12436993399051706165 12678112262946902911 1904026271270080436 12528807069278305552 9479502770783896202 15380077102024745256 8572314604163354143 824485111213054217 8717947198790743119 14087439498269366138 935999290113506002 7606906953649888452 16509501381748508008 13292037181495994667 3023647061013881122 7671216085817127101 2222579464432488834 12438354402514869840 12936172057390307637 154324765240902145 840539628371537144 8041760078298837765 811195668727696265 8772609491870182520 12669394102783628289 14099631451341527571 3788152532335476837 8225782965100296460 2877568494141173936 630039643593582372 2448758334796574893 2404766485414500215 17735247376850369712 102336446419742800 4463049008313581319 10411522274858555686 16697741305548371743 6684331776370482215 3427312784040080901 15065390165496609224 6209727358835990839 13561587070897874979 12610777247722691224 9807002472277555231 6618370953043408241 12767329836211536317 162599142985548295 268032935584731757 4581051638683980908 8717869364432835614 15891144165920702342 121136799875271887 3632412353326032854 13390256831022258306 16025547173791730725 18303684417045613255 18424580617600428101 18403708782900825286 18364870160125607595 8760707609287121272 10225546223228873665 8418922481651874679 2616281190980253841 7979808949747853056 4828631687348723335 234
next_genome_id: 9600
next_species_id: 16
threshold: 6
innovations:
  next_node: 15
  next_innovation: 26
  connections: [[0, 5, 0], [0, 6, 5], [0, 9, 14], [1, 5, 1], [1, 6, 6], [1, 7, 10], [1, 8, 12], [2, 5, 2], [2, 6, 7], [2, 10, 16], [3, 5, 3], [3, 6, 8], [3, 11, 18], [3, 13, 22], [4, 5, 4], [4, 6, 9], [4, 12, 20], [4, 14, 24], [7, 6, 11], [8, 5, 13], [9, 5, 15], [10, 6, 17], [11, 6, 19], [12, 5, 21], [13, 5, 23], [14, 6, 25]]
  splits: [[0, 5, 9], [1, 5, 8], [1, 6, 7], [2, 6, 10], [3, 5, 13], [3, 6, 11], [4, 5, 12], [4, 6, 14]]
genomes:
  - id: 9500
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
  - id: 9501
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.06443278415878279, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9806002694047194, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0952396819553147, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0698671830453323, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.627173938678887, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.0667074461556796, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0473737013072422, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9941830917001984, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.068838328545692, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 1.5637825615038452, enabled: true}
  - id: 9502
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.238182889211564, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5288698586858605, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.33223241646046553, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.543377172772717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3611481564731513, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.073941697415942, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.19660684724431868, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9325075273079817, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2652494965780363, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7970139405166826, enabled: true}
  - id: 9503
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.518348348166245, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7369721735931344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.141541153397179, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6165986606648395, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8651578076808247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9849117322205512, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2930629104110658, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7857053447202431, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5904252182704725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1985476339276715, enabled: true}
  - id: 9504
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8467297794366344, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0577336223180054, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.141541153397179, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1388573437026006, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3237717883674647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.223605100658377, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3808878753811904, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.464949777442079, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.41716740238496997, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8960852121445695, enabled: true}
  - id: 9505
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
      - {innovation: 0, source: 0, target: 5, weight: 1.003471523912565, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0445025714134024, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8608535006824505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4697143382720289, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3237717883674647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5286788661484896, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3923768783161766, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5246615601019213, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6181379698696562, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3480681238716363, enabled: true}
  - id: 9506
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.518348348166245, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.884342691292725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8306083293529871, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3875269010661921, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.36090912135398656, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5111972390853259, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9963078626242399, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8392233243770413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5904252182704725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1152977035993947, enabled: true}
  - id: 9507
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
      - {innovation: 0, source: 0, target: 5, weight: 0.8801299257384958, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.184343943691011, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.683054841598481, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1056096332545102, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.17332272697525397, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.602211444286203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8488761306107012, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9325075273079817, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.068838328545692, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1152977035993947, enabled: true}
  - id: 9508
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
      - {innovation: 0, source: 0, target: 5, weight: -0.6424287965624478, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.884342691292725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.104582496703322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1056096332545102, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3237717883674647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.237876584318374, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8318139512232708, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5240265118208933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5762968996653686, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1152977035993947, enabled: true}
  - id: 9509
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5397318401242781, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8759149588980426, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.104582496703322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8196315109404224, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8679037611403331, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.267907868973616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9872740499897033, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7636563291512313, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7851125629784086, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1152977035993947, enabled: true}
  - id: 9510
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
      - {innovation: 0, source: 0, target: 5, weight: 1.4021893461155743, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.884342691292725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3191056731659925, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6025287891963916, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5877946526851054, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.174009285276246, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0473737013072422, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5240265118208933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.38721599392484063, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 1.1307501442378534, enabled: true}
  - id: 9511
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
      - {innovation: 1, source: 1, target: 5, weight: 1.0453001529815682, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6524219542242439, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9534844836707583, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4985474541803656, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.8862147463443772, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8488761306107012, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.115385073172745, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2652494965780363, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1152977035993947, enabled: true}
  - id: 9512
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6558213167451812, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9806002694047194, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.507732107610079, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6025287891963916, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.088937699925619, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.82398350365083, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8624666437284447, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9941830917001984, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3303162039828209, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1307501442378534, enabled: true}
  - id: 9513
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
      - {innovation: 0, source: 0, target: 5, weight: 0.7361327798299954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5288698586858605, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.289267475288271, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.586378582235574, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3520982954067107, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2924447688922225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7820705169592147, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2390065296189627, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3950249153060885, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9616634649048086, enabled: true}
  - id: 9514
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8801299257384958, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0453001529815682, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6524219542242439, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8114577214403212, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4917416427726897, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.602211444286203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8488761306107012, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1699937979577468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2652494965780363, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1152977035993947, enabled: true}
  - id: 9515
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9601441585336328, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0135578872583846, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.104582496703322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.680743598498226, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7389948013697426, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.0081109230218246, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.19660684724431868, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.12912430639731, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.35239603651290663, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6427537452521979, enabled: true}
  - id: 9516
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.533303577329649, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7248076847678051, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0251999081179217, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.586378582235574, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8364055992059243, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.059046802307069, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3266267070040496, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.302464852808144, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11436151427127061, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9616634649048086, enabled: true}
  - id: 9517
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4021893461155743, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9410514968482355, enabled: false}
      - {innovation: 2, source: 2, target: 5, weight: -2.507732107610079, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6025287891963916, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.627173938678887, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.47263259875619656, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0473737013072422, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9941830917001984, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8531251339566046, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 0.6250939555404239, enabled: true}
      - {innovation: 12, source: 1, target: 8, weight: 1, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: -0.9410514968482355, enabled: true}
  - id: 9518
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
      - {innovation: 0, source: 0, target: 5, weight: 0.8467297794366344, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.884342691292725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08522335192308172, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6258514049096269, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.36090912135398656, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.094060100974733, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.19009382781793405, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5240265118208933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11436151427127061, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.299570631088349, enabled: true}
  - id: 9519
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0352933105264608, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9806002694047194, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15768057101142724, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8114577214403212, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4917416427726897, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.0667074461556796, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2600052578803642, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9941830917001984, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2652494965780363, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 1.1152977035993947, enabled: true}
  - id: 9520
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5683569639794348, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8218317000030682, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.141541153397179, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8302627087805978, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.088937699925619, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.240364213399583, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.19660684724431868, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4378961813594476, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3303162039828209, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 0.9465560033638781, enabled: true}
      - {innovation: 18, source: 3, target: 11, weight: 1.3255876342585629, enabled: true}
      - {innovation: 19, source: 11, target: 6, weight: 0.5904252182704725, enabled: true}
  - id: 9521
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
      - {innovation: 0, source: 0, target: 5, weight: 0.7376915757304789, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9095824166858129, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.020380445982533857, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36218830538548774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8100736517331628, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.603323116820229, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5227330052728313, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.738965186697917, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04534285585156084, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1806857559020925, enabled: true}
  - id: 9522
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
      - {innovation: 0, source: 0, target: 5, weight: 0.13789226523304488, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.799571461142864, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.148548364290795, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36218830538548774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7219019612635056, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.603323116820229, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5227330052728313, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.890075862005181, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3117191287568449, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1806857559020925, enabled: true}
  - id: 9523
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8467297794366344, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.884342691292725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8327209886575357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1388573437026006, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.48442028075821925, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.094060100974733, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.19660684724431868, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5240265118208933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1438630689413176, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1152977035993947, enabled: true}
  - id: 9524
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
      - {innovation: 0, source: 0, target: 5, weight: 1.3924767011635522, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7369721735931344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9783228382094444, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6663935057234087, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3237717883674647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.032512937376808, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.411553540461948, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.743115194076147, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9148267111447108, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8960852121445695, enabled: true}
  - id: 9525
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8906407899694602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7369721735931344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.289267475288271, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6813499186115104, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6073879758650593, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.032512937376808, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4861679666923202, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7147931081572365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2652494965780363, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9702717928860694, enabled: true}
  - id: 9526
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
      - {innovation: 0, source: 0, target: 5, weight: -0.15462432737957732, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5288698586858605, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.289267475288271, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36218830538548774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3237717883674647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6737801404365937, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3596246975667172, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7147931081572365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.06289096296026353, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6427537452521979, enabled: true}
  - id: 9527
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
      - {innovation: 0, source: 0, target: 5, weight: 1.518348348166245, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.796528258111767, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8306083293529871, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36218830538548774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8651578076808247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9849117322205512, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9963078626242399, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8392233243770413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5904252182704725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7898958875098221, enabled: true}
  - id: 9528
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
      - {innovation: 0, source: 0, target: 5, weight: 1.003471523912565, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5288698586858605, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08819970613797398, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4697143382720289, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.640817889961041, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4071707172732992, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3923768783161766, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8864979996581368, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.31606054481538304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8405352900979038, enabled: true}
  - id: 9529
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
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.238182889211564, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3967905350777055, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.123119490012943, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1388573437026006, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.785387814767151, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.0081109230218246, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.19660684724431868, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.464949777442079, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.49607244309119336, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8960852121445695, enabled: true}
      - {innovation: 18, source: 3, target: 11, weight: 1.3255876342585629, enabled: true}
      - {innovation: 19, source: 11, target: 6, weight: 0.5904252182704725, enabled: true}
  - id: 9530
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
      - {innovation: 0, source: 0, target: 5, weight: 0.8467297794366344, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7369721735931344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0841015954401565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36218830538548774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3237717883674647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5435439720971955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26312654025474214, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.3459340249596377, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5904252182704725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8299902298466713, enabled: true}
  - id: 9531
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
      - {innovation: 0, source: 0, target: 5, weight: 1.518348348166245, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7369721735931344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9335607654243003, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36218830538548774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8651578076808247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9849117322205512, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.020620238374176, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1976058788576518, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5904252182704725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.674160088920069, enabled: true}
  - id: 9532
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
      - {innovation: 0, source: 0, target: 5, weight: 1.518348348166245, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9317367712456797, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8306083293529871, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36218830538548774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8651578076808247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9849117322205512, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1416860620041307, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8392233243770413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5904252182704725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1198522940257158, enabled: true}
  - id: 9533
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
      - {innovation: 2, source: 2, target: 5, weight: -0.757273204894324, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36218830538548774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8408850939465263, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.094060100974733, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9354597809899742, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5240265118208933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8859078437516436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1152977035993947, enabled: true}
  - id: 9534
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
      - {innovation: 0, source: 0, target: 5, weight: 1.0448413150422649, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5288698586858605, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.289267475288271, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.586378582235574, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3237717883674647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.059046802307069, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3146020290869078, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8864979996581368, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2652494965780363, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9616634649048086, enabled: true}
  - id: 9535
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2170253839707006, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5288698586858605, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.026618640248788, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8114577214403212, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4917416427726897, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.602211444286203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6012819879644922, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8864979996581368, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07928477999327255, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9853638865947031, enabled: true}
  - id: 9536
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.238182889211564, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8759149588980426, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8120055512420414, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1056096332545102, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3611481564731513, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.378933069349622, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.19660684724431868, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9325075273079817, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.068838328545692, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.34688158749015796, enabled: true}
  - id: 9537
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.533303577329649, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5288698586858605, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0251999081179217, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.543377172772717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3611481564731513, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.3680933274269584, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7961336290857068, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9325075273079817, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3737386384916413, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7140386063376196, enabled: true}
  - id: 9538
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8906407899694602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5973537798018986, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.289267475288271, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6813499186115104, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5007156132096705, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.032512937376808, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.411553540461948, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7147931081572365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2652494965780363, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8960852121445695, enabled: true}
  - id: 9539
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.238182889211564, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.457944094478745, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8432598767632155, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.543377172772717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5316854667353574, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.073941697415942, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.19660684724431868, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.717288225830273, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.004173089087381288, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8960852121445695, enabled: true}
  - id: 9540
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9456419677657444, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9193774449389593, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.11517644950376052, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36218830538548774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8092703643722383, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.073941697415942, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.19660684724431868, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9248051951934516, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2652494965780363, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1776414946059962, enabled: true}
  - id: 9541
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1555199588115954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9942539721889871, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7560396892273336, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9836425691759849, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.088937699925619, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.240364213399583, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7000764038046186, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7147931081572365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.014490127989596313, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9831625812726135, enabled: true}
  - id: 9542
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6401486594705141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8218317000030682, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.141541153397179, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.34355535846515883, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3237717883674647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4071707172732992, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.182551926276435, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7147931081572365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08948782537910915, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.37100934076896186, enabled: true}
  - id: 9543
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.30855582516081104, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.697188137405226, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.11517644950376052, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6042417783972618, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7831326578638559, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.703783185609529, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12047285867452363, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9248051951934516, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.26393666356571177, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.252013078577752, enabled: true}
  - id: 9544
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
      - {innovation: 0, source: 0, target: 5, weight: 1.238182889211564, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5288698586858605, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8120055512420414, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.043207824655156046, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3611481564731513, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7884918353590111, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3923768783161766, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.14318949610802, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5777759799114239, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8960852121445695, enabled: true}
  - id: 9545
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5273353795329883, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9806002694047194, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.507732107610079, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6025287891963916, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.627173938678887, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.0667074461556796, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0473737013072422, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10689985944423275, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8531251339566046, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 0.3687285487409766, enabled: true}
  - id: 9546
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.238182889211564, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5288698586858605, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.11517644950376052, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8736363603251391, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.324496352628547, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.703783185609529, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12047285867452363, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9325075273079817, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.26393666356571177, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8109447768718487, enabled: true}
  - id: 9547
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
      - {innovation: 0, source: 0, target: 5, weight: 0.9806735351368647, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0445025714134024, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9783228382094444, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3121325816226309, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3237717883674647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4071707172732992, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3923768783161766, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.743115194076147, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3708884374434671, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1307501442378534, enabled: true}
  - id: 9548
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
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
      - {innovation: 4, source: 4, target: 5, weight: 3.088937699925619, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1798414685236804, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5492324352678312, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.07490128857256, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3303162039828209, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 1.1152977035993947, enabled: true}
  - id: 9549
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.06443278415878279, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8759149588980426, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.289267475288271, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.021282816345504663, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1508147130263189, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.4655005811163453, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6127152103167215, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8864979996581368, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11436151427127061, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.05018865223020308, enabled: true}
  - id: 9550
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.533303577329649, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7248076847678051, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0251999081179217, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6025287891963916, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.627173938678887, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.0667074461556796, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3146020290869078, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9941830917001984, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8531251339566046, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 1.1307501442378534, enabled: true}
  - id: 9551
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
      - {innovation: 0, source: 0, target: 5, weight: -0.5397318401242781, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4096807155183724, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.104582496703322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1056096332545102, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3237717883674647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.094060100974733, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9354597809899742, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5240265118208933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11436151427127061, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1152977035993947, enabled: true}
  - id: 9552
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5397318401242781, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0453001529815682, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.104582496703322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1056096332545102, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4917416427726897, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.602211444286203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8186012287724312, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.115385073172745, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.068838328545692, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6015364513003202, enabled: true}
  - id: 9553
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
      - {innovation: 1, source: 1, target: 5, weight: 2.8759149588980426, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.141541153397179, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1056096332545102, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.362980439716166, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.378933069349622, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5519247802766828, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7147931081572365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.06289096296026353, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1152977035993947, enabled: true}
  - id: 9554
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
      - {innovation: 0, source: 0, target: 5, weight: 0.13789226523304488, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.006513324680172, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.148186469882344, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6515525000007918, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8100736517331628, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.0081109230218246, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32767039196397374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7584813701150335, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.688708549833114, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5637825615038452, enabled: true}
  - id: 9555
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5009902405110305, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0135578872583846, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.104582496703322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.680743598498226, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3237717883674647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.032512937376808, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3596246975667172, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.12912430639731, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2652494965780363, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6427537452521979, enabled: true}
  - id: 9556
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13789226523304488, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0777806129605754, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6524219542242439, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7055696327891828, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4917416427726897, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.1005331341754365, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5227330052728313, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8942312372441851, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3117191287568449, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7471470475318687, enabled: true}
  - id: 9557
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4021893461155743, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.828656289764283, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8120055512420414, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7449619141089869, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5186376309135172, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.0667074461556796, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.636049359739916, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9941830917001984, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1186845072683962, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 1.1307501442378534, enabled: true}
  - id: 9558
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8906407899694602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5288698586858605, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.289267475288271, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6813499186115104, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5487888239885087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.073941697415942, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.411553540461948, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9076713652904573, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2652494965780363, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8845355984358845, enabled: true}
  - id: 9559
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
      - {innovation: 0, source: 0, target: 5, weight: 1.003471523912565, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0445025714134024, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9783228382094444, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14803849442402472, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3237717883674647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4071707172732992, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3923768783161766, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.743115194076147, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5777759799114239, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7175295054695945, enabled: true}
  - id: 9560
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
      - {innovation: 0, source: 0, target: 5, weight: 0.8467297794366344, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5288698586858605, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.289267475288271, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.28298451529192303, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3237717883674647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.374755597560555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6012819879644922, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.765560292746358, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2652494965780363, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8960852121445695, enabled: true}
  - id: 9561
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2120504016352236, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5288698586858605, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.289267475288271, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8865132780701246, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0484931475220958, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.888766253124433, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.18722820472499213, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8864979996581368, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.09871578704473438, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8960852121445695, enabled: true}
  - id: 9562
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
      - {innovation: 0, source: 0, target: 5, weight: 0.8906407899694602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3072177441125112, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9783228382094444, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6358330920711828, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3514557319559353, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5041247072078625, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23143276677836622, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5771252619346696, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2617534162455972, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5201211545869102, enabled: true}
  - id: 9563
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
      - {innovation: 3, source: 3, target: 5, weight: -0.586378582235574, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5452639678491598, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2924447688922225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32767039196397374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.650245061267062, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1050601328765903, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9616634649048086, enabled: true}
  - id: 9564
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8467297794366344, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8759149588980426, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0952396819553147, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.28298451529192303, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3237717883674647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.223605100658377, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6012819879644922, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3684937618996449, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2652494965780363, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.125077721818195, enabled: true}
  - id: 9565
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
      - {innovation: 0, source: 0, target: 5, weight: 0.756135998121668, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7369721735931344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8306083293529871, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7942292921663507, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.627173938678887, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7934255343654715, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.043256932192640596, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5150287747278348, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8531251339566046, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 0.48280439061373004, enabled: true}
  - id: 9566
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
      - {innovation: 0, source: 0, target: 5, weight: 0.920538293074193, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7369721735931344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.38819140215476095, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1568854378446412, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5938238182457796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.267907868973616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9354597809899742, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5240265118208933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11436151427127061, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1152977035993947, enabled: true}
  - id: 9567
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.533303577329649, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7248076847678051, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.122960490549102, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36218830538548774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.872592093783024, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.059046802307069, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3146020290869078, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4441907456418073, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2652494965780363, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1593816627013123, enabled: true}
  - id: 9568
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4021893461155743, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.168266601969336, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.507732107610079, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6813499186115104, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09616577598895326, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.032512937376808, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.411553540461948, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7147931081572365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8531251339566046, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 0.9351162273953233, enabled: true}
  - id: 9569
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5397318401242781, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7838472679472406, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2729822491620648, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1056096332545102, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1312366329599426, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.378933069349622, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1402834470312205, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9325075273079817, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.068838328545692, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1152977035993947, enabled: true}
  - id: 9570
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.048532411688020693, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7369721735931344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9420273031434672, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36218830538548774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8651578076808247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.196983844714823, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32767039196397374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7147931081572365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5904252182704725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1152977035993947, enabled: true}
  - id: 9571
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
      - {innovation: 1, source: 1, target: 5, weight: 1.1858760014294354, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8306083293529871, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2354990079624642, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8408850939465263, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.267907868973616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32767039196397374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2650959200156375, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3712959349368722, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1152977035993947, enabled: true}
  - id: 9572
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
      - {innovation: 0, source: 0, target: 5, weight: 0.8801299257384958, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9095824166858129, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.246725795618397, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8114577214403212, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8092703643722383, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.703783185609529, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12047285867452363, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9248051951934516, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1331297436908277, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.252013078577752, enabled: true}
  - id: 9573
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.518348348166245, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11651585775533724, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8306083293529871, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.10885639122797558, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8651578076808247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5882197384689714, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5309566840133466, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8985802037624664, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0764282771023281, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1152977035993947, enabled: true}
  - id: 9574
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
      - {innovation: 1, source: 1, target: 5, weight: 1.2949197907929897, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5880925437688851, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.15323746893935086, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.443344308933574, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.032512937376808, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32767039196397374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7147931081572365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2652494965780363, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8960852121445695, enabled: true}
  - id: 9575
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.46397773672398746, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8759149588980426, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.104582496703322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.851147379119395, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1669496525648635, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.240364213399583, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1229728588278434, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.145279421723231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3303162039828209, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 1.1152977035993947, enabled: true}
  - id: 9576
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.533303577329649, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.24447249234663498, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0251999081179217, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36218830538548774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3953758406132626, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.603323116820229, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3146020290869078, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.738965186697917, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3117191287568449, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1806857559020925, enabled: true}
  - id: 9577
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.46397773672398746, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9806002694047194, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.507732107610079, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2079977442268446, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.088937699925619, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.143991821766691, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0473737013072422, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7444725485974644, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3303162039828209, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 1.8410486910045527, enabled: true}
  - id: 9578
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
      - {innovation: 0, source: 0, target: 5, weight: 1.518348348166245, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7369721735931344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8306083293529871, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36218830538548774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8651578076808247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5334871545749245, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5236807726016846, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4767619120003728, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5904252182704725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1152977035993947, enabled: true}
  - id: 9579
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
      - {innovation: 0, source: 0, target: 5, weight: 1.003471523912565, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0445025714134024, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.38002561000536994, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4697143382720289, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3237717883674647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.614216545491478, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3923768783161766, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.743115194076147, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5777759799114239, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1307501442378534, enabled: true}
  - id: 9580
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.952000428018569, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8759149588980426, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.437408645577509, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.40490598552298485, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3237717883674647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.378933069349622, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1402834470312205, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6938584537262282, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.068838328545692, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1152977035993947, enabled: true}
  - id: 9581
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
      - {innovation: 0, source: 0, target: 5, weight: 0.5227268872868706, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.884342691292725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9211313051483068, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.975254388859244, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.36090912135398656, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7268873327669567, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32767039196397374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5240265118208933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.890823035305026, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1152977035993947, enabled: true}
  - id: 9582
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5008337782373422, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7369721735931344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.549959775422417, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36218830538548774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8651578076808247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.267907868973616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.35573686869261933, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7147931081572365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.523358924287478, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1152977035993947, enabled: true}
  - id: 9583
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
      - {innovation: 0, source: 0, target: 5, weight: 0.7361327798299954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5288698586858605, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.289267475288271, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.586378582235574, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3237717883674647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2924447688922225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.24981387968432506, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8864979996581368, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4120882703695453, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9616634649048086, enabled: true}
  - id: 9584
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.40281958583586475, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8759149588980426, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.104582496703322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1056096332545102, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3237717883674647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.378933069349622, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1402834470312205, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9325075273079817, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8955325881955383, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1152977035993947, enabled: true}
  - id: 9585
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8467297794366344, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5288698586858605, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8120055512420414, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3434521232380807, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3237717883674647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.6934743104809726, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6012819879644922, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9325075273079817, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2652494965780363, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8960852121445695, enabled: true}
  - id: 9586
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.46397773672398746, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7369721735931344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.507732107610079, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7400373715137463, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8474119341718549, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.240364213399583, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2233193420561241, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.145279421723231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3303162039828209, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 1.4120784886529671, enabled: true}
  - id: 9587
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
      - {innovation: 0, source: 0, target: 5, weight: 0.8906407899694602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7369721735931344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8306083293529871, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3288582905510429, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5850669583224601, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7126230878252677, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32767039196397374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8864979996581368, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6299990396431214, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1152977035993947, enabled: true}
  - id: 9588
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4021893461155743, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9806002694047194, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.507732107610079, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6025287891963916, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.627173938678887, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4132835942385147, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.755488348956884, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9941830917001984, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3620533635456882, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1307501442378534, enabled: true}
  - id: 9589
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.518348348166245, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7369721735931344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8306083293529871, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36218830538548774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5036347308686941, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7832482588439305, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.49031803030682086, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8392233243770413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5904252182704725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1152977035993947, enabled: true}
  - id: 9590
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.014717130174855, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7248076847678051, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0251999081179217, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36218830538548774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.04440436484002891, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.059046802307069, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3146020290869078, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8864979996581368, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2652494965780363, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2646857295977427, enabled: true}
  - id: 9591
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.518348348166245, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.333762040862255, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.580361453086323, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36218830538548774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8651578076808247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9849117322205512, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3257414331011349, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1792855799397137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8124791020003098, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1152977035993947, enabled: true}
  - id: 9592
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5397318401242781, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.9823530323834886, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.104582496703322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1056096332545102, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3237717883674647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.378933069349622, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1402834470312205, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9325075273079817, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.068838328545692, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1152977035993947, enabled: true}
  - id: 9593
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3650231911876548, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.384947663176625, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.104582496703322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.32051695880638353, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9608163238527022, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1766864805284618, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6410288516243845, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.12912430639731, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.49169573622136775, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6427537452521979, enabled: true}
  - id: 9594
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8906407899694602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.884342691292725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8327209886575357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3875269010661921, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.36090912135398656, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3862274116481728, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6232548092963859, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.29972317420477, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4160435607464449, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1152977035993947, enabled: true}
  - id: 9595
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.46397773672398746, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7369721735931344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.096986698490218, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0769951994446443, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.088937699925619, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.240364213399583, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2233193420561241, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.145279421723231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3303162039828209, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 1.1307501442378534, enabled: true}
  - id: 9596
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9601441585336328, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2250097141809277, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9323458300778911, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1388573437026006, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.785387814767151, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.0081109230218246, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5295677776951212, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.464949777442079, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2595219722797315, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9305024066546503, enabled: true}
      - {innovation: 18, source: 3, target: 11, weight: 1.3255876342585629, enabled: true}
      - {innovation: 19, source: 11, target: 6, weight: 0.5904252182704725, enabled: true}
  - id: 9597
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8060737403568066, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7369721735931344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8306083293529871, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06147303214135208, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.005056935042833777, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.267907868973616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2233193420561241, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7147931081572365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3303162039828209, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1152977035993947, enabled: true}
  - id: 9598
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8906407899694602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7369721735931344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.289267475288271, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6813499186115104, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8408850939465263, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.267907868973616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.411553540461948, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7147931081572365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18950933280562554, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1152977035993947, enabled: true}
  - id: 9599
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
      - {innovation: 0, source: 0, target: 5, weight: 1.518348348166245, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.845428235530286, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.141541153397179, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36218830538548774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8651578076808247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.4436472864311365, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9963078626242399, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7400125731751281, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5904252182704725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6427537452521979, enabled: true}
species:
  - id: 0
    best_fitness: 3.508175573600449
    last_improved: 62
    created: 0
    members: [9500, 9501, 9502, 9503, 9504, 9505, 9506, 9507, 9508, 9509, 9510, 9511, 9512, 9513, 9514, 9515, 9516, 9517, 9518, 9519, 9520, 9521, 9522, 9523, 9524, 9525, 9526, 9527, 9528, 9529, 9530, 9531, 9532, 9533, 9534, 9535, 9536, 9537, 9538, 9539, 9540, 9541, 9542, 9543, 9544, 9545, 9546, 9547, 9548, 9549, 9550, 9551, 9552, 9553, 9554, 9555, 9556, 9557, 9558, 9559, 9560, 9561, 9562, 9563, 9564, 9565, 9566, 9567, 9568, 9569, 9570, 9571, 9572, 9573, 9574, 9575, 9576, 9577, 9578, 9579, 9580, 9581, 9582, 9583, 9584, 9585, 9586, 9587, 9588, 9589, 9590, 9591, 9592, 9593, 9594, 9595, 9596, 9597, 9598, 9599]
    representative:
      id: 9463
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
        - {innovation: 0, source: 0, target: 5, weight: 1.518348348166245, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.7369721735931344, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.8306083293529871, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.36218830538548774, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.8651578076808247, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.9849117322205512, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.9963078626242399, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.8392233243770413, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.5904252182704725, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.1152977035993947, enabled: true}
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
# checksum fnv1a64 df505e24f8124178
