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

rng: 17192371943495517995 2669532703335332030 5942798580937714289 5820393667763486009 14109068270666180629 9074722570484356893 18164199564853533134 7391521942033753791 6838555815798167652 5387733045072276254 7389136356213444881 10748615239230366489 4428621653544865198 3643958599963940965 8250362388640235972 16685025889111651117 6728759390051195901 6112866169787094813 6672772828342896631 4292251373156379959 10491597898932938160 3697694851560339538 17981602323317997794 3654524902384915480 14096969676570017635 4545083084543627781 1215601685104431968 6676499876900691505 3940297412463443126 14424883530930074289 18097181014419636450 12934463891433315181 3847287116603795935 1541547719861079123 2588594408187805121 14100125306287327618 6580909425375652684 9529059996855671295 8573185592710152840 15745782053576678162 4919433342842244717 7199708063974789343 15144418356851687232 17700696169847177961 2868454066377545239 16190784064506262055 3623751080269508593 2096001952563138218 11615999835295769442 15120079284889612972 16081853115815160171 9420713109575314437 10555856155912698465 5044679431342387455 16439481629138287327 14665932642013772715 16609226699197209457 2577535329453245790 16746709261938931485 15801019263862552912 110258263772706464 13455081295880902887 325991594129465391 1898543111077155825 16229280864164554626 4101810711655574409 18429501897969429093 1294369847317684342 3288015954907284163 11299448863768664209 15964606032402109698 2532785496112304554 11130033868629503247 8047653720327548371 8715597849259324907 16460571480528690180 14093224577674494226 12871377361846929108 4473912218814341361 5237566935669025813 17379158732493550758 281573146824645521 15055492919204743396 9860817477173255955 1749338435935844914 3238124775274488412 5859679059525353796 6772882746112264842 3047785722169678976 14391513919808218060 15941217093805392762 6977666324628061996 2874178635427503083 12233943186114729738 7766012840094811212 16020915291408108342 9011152438926467314 10758053340563964471 4752454622217738746 313800846383309578 3360369827863414379 12758428315395387152 16449087196362971036 7602299074413619432 17486973459621076621 14804900128522969171 16855070741947012258 6648178695229935242 9293812861292877482 4784409418102192405 14941974102019251587 5590779007352154448 2457428180652450655 6909947632692711844 7992782599902448 1480566261440195441 12142655248717637121 2202312578765876211 13326584106958064907 4557409401579807552 7855958520754394477 18235618868859841170 3095114882766660444 10125326877121656043 4152315998811293274 13691647319018072431 8353714250689367645 8231085166023314335 5877603866662481683 13913565166806154664 3843779121484169443 14728095927962088784 16853101734804522017 3051801659228230129 17850861518699992765 4496435245689545929 10468034680292062535 14756627091600573851 9105669899981220982 8489966266167716285 7258344771279441448 13371665984527872649 11355176061695551701 4257934962658952750 11976360263743807206 12126710138795677750 1406859115933392861 1257284522318325952 15615550018072234094 4392447780653807114 1128935913531445243 14866640703195017768 15572923470059074602 4375761694265458033 8109128953623976111 12829887870690786155 2043859767120478792 10352042050103687644 12241177768586454404 17406053438966347748 10039720621435005210 9318121725416607072 2280888592521835131 12797814626405682480 5098793977564216282 14320815709710137513 3113914269010424777 6510620405266689816 18275207021712508335 5398659386079745227 17510161284670012087 3239426245917707006 8766868309866700139 12388482032959784286 14018634113221506135 14011526984626293784 13437444552929962013 17193051113222076346 18002913128157863935 17150960798485580476 1724669459301356880 6585362746381338515 8758185921927230327 7554174652663756308 9217071788296542596 4418281458735874804 2863117599224615168 14446689383596137295 10090265619229518967 12566228862773631990 4334012512753355369 11249762926063958560 5373812815643824038 2121820786967143909 12502530262077605284 13114543655899299848 3599225591348051031 1918378551447532503 921669552524568410 6183238192390792904 3629538176279334367 655961225954415163 7370619771084948696 7225600678163113447 2129564338400253724 3441649669469128670 1493560897307744001 13030725407000241433 14049978784665184705 15529831704668146004 7905458016225545049 15592423043027341887 10983969231753587938 14291518940020075793 8348069319681818003 7780968773137036733 18423536628746060374 3458160016735465706 14191037527635233384 13417096277894766748 1223430513299210725 17671725026794760859 1551913133439803544 15016578154693206073 15686194700265062788 12145554995702178307 16005089973052505907 8243010947747686244 1293907259610942608 1484531534322277892 6281600795155092123 9655072679835782533 3445589121449401988 7028231857834047528 3607909247747058503 5172912405329560565 9152328241156249979 7695981992958900181 9037936208941424901 13855705519228599182 17253157329285244074 2658207709353969729 7236856741593078181 7178928080080361151 2453222986720867057 16384661185618556917 12916300677003990346 4086574268259225531 1121526500581667219 15896801163481236656 6390017928882702432 2871044543003372235 678144957682381235 13941141142897695839 16554965429684139638 12472744125683776241 15973216180382635047 1339775048306353274 18419812536777728933 3481253277369422571 1518432934311022268 11445904350433680381 14508784238284982669 17506891370895753265 11163848937192296184 11852095816766023440 6396497996865506341 17857436540599057341 6460287572423380502 13430229553619184788 6491861824848348992 10288135959609474515 14816383473787206528 10366073965295667902 10127435350056099855 5545015050124140096 13160107225995452313 5979992792345569766 11278052614217720756 9917246631391026362 8504049046259009722 11607359720345419857 13658729765853589556 11176059644358315229 15106762225789712473 5010339185242255285 12805570057441746782 14296423680569129367 7111369680964013467 4685358335165674006 4788642562665458678 1979140280834572459 2440478954105058066 2792184105097921497 6787507574950767319 16890836236497432499 13720563790629045123 8746994934194168026 9013052071200181151 16206418310823976300 15659424272324453236 3448014595990032115 484257920124479740 5338420758280034700 907613872288049323 7639544238462880 5751435530633079803 10490467828148301929 11562042094675541379 7850700442740228177 2084206943645281287 3101586386051088663 73
next_genome_id: 10000
next_species_id: 109
threshold: 6
innovations:
  next_node: 15
  next_innovation: 32
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 13, 28], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 10, 22], [1, 14, 30], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 9, 20], [3, 11, 24], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 12, 26], [9, 6, 21], [10, 8, 23], [11, 7, 25], [12, 6, 27], [13, 8, 29], [14, 7, 31]]
  splits: [[0, 8, 13], [1, 7, 14], [1, 8, 10], [3, 6, 9], [3, 7, 11], [4, 6, 12]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7129149712599253, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.281769997033651, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1834924414350514, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.47955176666485333, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18270054536195346, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.36073413505283614, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2630989365557068, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8334108643912497, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8484239061955606, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6020609734611686, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7071437798670135, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7799944894128635, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7468590085978727, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3113754124608293, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5973747364425877, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7127140017178762, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16764148469088092, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.114617724055104, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.004521187654963121, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5223187715614133, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1135750088558587, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.281769997033651, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1834924414350514, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8978513647484896, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18270054536195346, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.36073413505283614, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.31381304962075385, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5195960739296075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8484239061955606, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6020609734611686, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.509010362224977, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7799944894128635, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7468590085978727, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6786755727330835, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7261715722763256, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7127140017178762, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16764148469088092, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.16158601423638896, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.26429937569431267, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5223187715614133, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8238563076404892, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.281769997033651, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6797754016696218, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7233768325288605, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.17642691998072238, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.36073413505283614, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.019478394937164856, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5414156023662671, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8484239061955606, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.471410308822425, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5294384551270461, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7799944894128635, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9612147155262654, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3113754124608293, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5973747364425877, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.06469904688679262, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1551259846140219, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9639614935458098, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5323325789190376, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.896686938335545, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1815865179368905, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.281769997033651, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1834924414350514, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0721811754600436, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4333562705597649, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.36073413505283614, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2630989365557068, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2621079655441099, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8484239061955606, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.471410308822425, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7071437798670135, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.23136917810719115, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7468590085978727, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.36658129125083366, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7261715722763256, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7127140017178762, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4465998566845686, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.295769213188393, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4007603518376338, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5223187715614133, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8238563076404892, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.281769997033651, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1834924414350514, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.30519828392076687, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.17642691998072238, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.36073413505283614, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2630989365557068, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5414156023662671, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8484239061955606, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.471410308822425, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9202096071132827, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7799944894128635, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7468590085978727, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.13722748976626545, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5973747364425877, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6521630997419181, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1551259846140219, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.114617724055104, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6043558673539804, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.896686938335545, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7129149712599253, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.281769997033651, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.67485741060912, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.47955176666485333, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18270054536195346, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.009424467566808148, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0849593548773519, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4573762613908819, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8484239061955606, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6020609734611686, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.038703004393735085, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7799944894128635, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7468590085978727, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6030532183228331, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5973747364425877, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7127140017178762, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16764148469088092, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.114617724055104, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8455910946294606, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5223187715614133, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7129149712599253, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.281769997033651, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1834924414350514, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.47955176666485333, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18270054536195346, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.36073413505283614, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2630989365557068, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8334108643912497, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8484239061955606, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6020609734611686, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3542884933952921, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7799944894128635, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4123607784195731, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3113754124608293, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5973747364425877, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5816445989195477, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16764148469088092, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.114617724055104, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.004521187654963121, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5223187715614133, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7129149712599253, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.412187504535646, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0117018432753433, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8464831550143768, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19186432383235114, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.36073413505283614, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10480853787764591, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8334108643912497, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4337168411672847, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6020609734611686, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0299652171395812, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8027559601724804, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6306960665379805, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3113754124608293, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5973747364425877, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.017161599889864876, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16764148469088092, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.114617724055104, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.004521187654963121, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.0388969609484944, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7129149712599253, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.281769997033651, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1834924414350514, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.47955176666485333, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1800932198375638, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.36073413505283614, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.105728976913369, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2636255150947675, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8484239061955606, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6020609734611686, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3678755879362028, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7799944894128635, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.783336392825152, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3113754124608293, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7261715722763256, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7127140017178762, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4760587061438588, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.114617724055104, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4007603518376338, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.0388969609484944, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7129149712599253, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.281769997033651, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.588152628387228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8464831550143768, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.17642691998072238, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.36073413505283614, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0527543539156192, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8334108643912497, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8484239061955606, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.471410308822425, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.13655107987745474, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7799944894128635, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.180688544255999, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5589745809043334, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5973747364425877, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.06469904688679262, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1551259846140219, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.114617724055104, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6043558673539804, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6321710062456265, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1135750088558587, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8298631874248799, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1834924414350514, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.47955176666485333, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1800932198375638, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.36073413505283614, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.31381304962075385, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3305349025930455, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8563371073197787, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.745154776291124, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7071437798670135, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7799944894128635, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7468590085978727, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.19865299997923724, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9206771784358607, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7127140017178762, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16764148469088092, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.114617724055104, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4007603518376338, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5223187715614133, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8413906720841545, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3825507519009252, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.67485741060912, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.22590606234760874, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18270054536195346, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.36073413505283614, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0849593548773519, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4573762613908819, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8484239061955606, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6020609734611686, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7071437798670135, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.9358211341694376, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7468590085978727, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3113754124608293, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5973747364425877, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7127140017178762, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5668536996009559, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.114617724055104, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8455910946294606, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5223187715614133, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1135750088558587, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5733462623467611, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1834924414350514, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2493295637643471, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.059756178524442635, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.36073413505283614, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.31381304962075385, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6554231653828246, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8484239061955606, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.745154776291124, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.36691072481077297, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7799944894128635, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7468590085978727, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2822260202200304, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7261715722763256, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4483449217228632, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16764148469088092, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.7968325260008613, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.43500578748884866, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5223187715614133, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7129149712599253, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.281769997033651, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7173823589579399, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8464831550143768, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5851307787735804, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9222917064437395, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2630989365557068, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8334108643912497, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4337168411672847, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.218354862665313, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3633927103491501, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7799944894128635, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6306960665379805, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3113754124608293, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5973747364425877, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5677722259848951, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.10305851033996849, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.114617724055104, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.004521187654963121, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5223187715614133, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7129149712599253, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.281769997033651, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1834924414350514, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0168268042998885, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.37128471914198635, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.36073413505283614, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2630989365557068, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7754879325139427, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8484239061955606, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.459703202136959, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5238844612129517, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7799944894128635, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7468590085978727, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3113754124608293, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5973747364425877, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7127140017178762, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16764148469088092, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.770637359501311, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4007603518376338, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5223187715614133, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1135750088558587, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.281769997033651, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1834924414350514, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.47955176666485333, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1800932198375638, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.36073413505283614, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2630989365557068, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8334108643912497, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3456497972005856, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6020609734611686, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7071437798670135, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5349734537180595, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6940190200522953, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.045368916439971, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.551657485346368, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7127140017178762, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16764148469088092, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.1107874182177415, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.004521187654963121, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5223187715614133, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5926867124441426, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.281769997033651, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1834924414350514, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.47955176666485333, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3501532034780379, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.36073413505283614, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2630989365557068, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8334108643912497, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8484239061955606, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.471410308822425, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9433520737632288, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8779125554317613, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7468590085978727, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3113754124608293, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5973747364425877, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.06469904688679262, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16764148469088092, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.114617724055104, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.004521187654963121, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5223187715614133, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7129149712599253, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.281769997033651, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.23468761546100148, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.47955176666485333, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18270054536195346, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.36073413505283614, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0849593548773519, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4573762613908819, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8484239061955606, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6020609734611686, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7792200025870144, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7799944894128635, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7468590085978727, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.648199266763497, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7261715722763256, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7127140017178762, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.27065010662605915, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.114617724055104, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8455910946294606, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5223187715614133, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.781600317239886, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4343494758539128, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0305337460712347, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.32399823312084985, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7433511095521176, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1810007893737888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4766888152973445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3459719798522439, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4811964422459881, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7046567120635278, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3391746598331398, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5737637496968448, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6802622319426218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.898899117559216, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5354329791750645, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13025942383839206, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7138915769564409, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9389741811403935, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.069809912686531, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.257642165323573, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.781600317239886, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7269671264446034, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0305337460712347, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2086543277860709, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7433511095521176, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1810007893737888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4766888152973445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3459719798522439, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2902607475355772, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7046567120635278, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3467703685547138, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5737637496968448, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.11773300919880703, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.282390553371333, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5354329791750645, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9106970367785405, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6338117516643376, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.605464207427913, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3186425263552364, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.257642165323573, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4689109732997614, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7472525139270625, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9528577119377892, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36178209056725386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.32113756957423006, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1810007893737888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.046520292829678, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6612568155551832, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4811964422459881, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.485924411535125, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3391746598331398, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5737637496968448, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6802622319426218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.2789694635250592, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.0879552360000313, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5230368462593985, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.18469929980196775, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9389741811403935, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3226704740643642, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9995628951345086, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.166277254138079, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4343494758539128, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0305337460712347, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.36471633782037904, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.23348839623939555, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1810007893737888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.076078274513152, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8999581501885106, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.711592860073426, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7056649574666265, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3391746598331398, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5737637496968448, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6802622319426218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.2789694635250592, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.87955881011233, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8240063764099924, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.24561440199327478, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9389741811403935, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4871096679109974, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9995628951345086, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4415213620513248, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4343494758539128, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0305337460712347, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8888667391354691, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4517663974534216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1810007893737888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.076078274513152, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6612568155551832, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4811964422459881, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9804727054214926, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.16939656585740331, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5737637496968448, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6802622319426218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.2789694635250592, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.0879552360000313, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09681422243475515, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7138915769564409, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9389741811403935, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4871096679109974, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9995628951345086, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0946645216927617, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4343494758539128, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1554247842868937, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.32399823312084985, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7433511095521176, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1810007893737888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4766888152973445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3459719798522439, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2902607475355772, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7046567120635278, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3391746598331398, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5737637496968448, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6802622319426218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.898899117559216, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5354329791750645, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13025942383839206, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4652677546929507, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9389741811403935, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.320341529632017, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.257642165323573, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.781600317239886, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0058624748720266, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0305337460712347, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.32399823312084985, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7433511095521176, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1810007893737888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4766888152973445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3459719798522439, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4811964422459881, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7046567120635278, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3531767115167033, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.34988081811748506, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6802622319426218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.898899117559216, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5354329791750645, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13025942383839206, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7138915769564409, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9389741811403935, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.069809912686531, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.257642165323573, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.975428786662786, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4343494758539128, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0305337460712347, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.49480163650194964, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.32724933515345767, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9634771174608371, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4766888152973445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3459719798522439, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4811964422459881, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7046567120635278, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3391746598331398, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5737637496968448, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6802622319426218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.898899117559216, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5354329791750645, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13025942383839206, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7138915769564409, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9389741811403935, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.069809912686531, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.257642165323573, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4689109732997614, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2992648592452052, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0305337460712347, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8888667391354691, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.090105805074431, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1810007893737888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.076078274513152, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6612568155551832, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4811964422459881, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7056649574666265, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.22202169428111335, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5737637496968448, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6802622319426218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.584353935511996, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2396792048518521, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13025942383839206, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7138915769564409, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9389741811403935, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4871096679109974, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9995628951345086, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.9821698185431864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4343494758539128, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0305337460712347, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8371210391676602, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7433511095521176, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1810007893737888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4766888152973445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3459719798522439, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4811964422459881, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.29584283625443053, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3391746598331398, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5737637496968448, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4430518427058274, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.2789694635250592, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.0879552360000313, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13025942383839206, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7138915769564409, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3664243365032561, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4871096679109974, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9995628951345086, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4689109732997614, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5782441782284828, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0305337460712347, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8888667391354691, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7433511095521176, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3364668595027116, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.076078274513152, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.11569857872276923, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5158950301829557, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7056649574666265, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5194647665927055, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3462858142904228, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8404827036883911, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.0339095939683434, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.0879552360000313, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13025942383839206, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7138915769564409, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9389741811403935, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4871096679109974, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.5443516956579644, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.781600317239886, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4343494758539128, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0305337460712347, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.32399823312084985, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1223006334252508, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1810007893737888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4766888152973445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3459719798522439, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.328152079814152, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7046567120635278, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3391746598331398, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5737637496968448, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8137705665683463, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.5805099133132194, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5354329791750645, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8616552727351876, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7138915769564409, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9389741811403935, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.069809912686531, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.257642165323573, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4689109732997614, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4343494758539128, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0305337460712347, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7316124949191323, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7433511095521176, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0587117828187125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4766888152973445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.21706048832018032, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4811964422459881, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7046567120635278, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3391746598331398, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44249226546452847, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2876390712903589, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.898899117559216, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5354329791750645, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5649106960367682, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7138915769564409, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9389741811403935, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4871096679109974, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9995628951345086, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.437322195632941, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4343494758539128, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.112161370975405, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5658169320687013, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7433511095521176, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1810007893737888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4766888152973445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3459719798522439, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7422195992131606, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7046567120635278, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3391746598331398, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5737637496968448, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3719306045644642, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.898899117559216, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1243366028248056, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13025942383839206, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8928236251433695, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9389741811403935, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.069809912686531, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1726779756789927, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4689109732997614, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4343494758539128, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0305337460712347, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.32399823312084985, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7433511095521176, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1990093533328157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4766888152973445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6612568155551832, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4811964422459881, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7056649574666265, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5400068086599417, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9696206849580316, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6802622319426218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.898899117559216, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.0879552360000313, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13025942383839206, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7138915769564409, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9389741811403935, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4871096679109974, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9995628951345086, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3531545129801374, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4343494758539128, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0305337460712347, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8897854483939154, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9734693449226646, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1810007893737888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.39741726368535013, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3459719798522439, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0666107071737492, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7046567120635278, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3391746598331398, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5737637496968448, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6194746204564293, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.690933439486309, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5354329791750645, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13025942383839206, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7138915769564409, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9389741811403935, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.069809912686531, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.697603990640997, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4689109732997614, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4049040523237095, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0305337460712347, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8888667391354691, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7433511095521176, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1810007893737888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.076078274513152, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8148723167657996, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7758953272231404, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8796775053735717, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3391746598331398, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.33513016666542195, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6802622319426218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.2789694635250592, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.0879552360000313, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.34930792625584495, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.2148159540401107, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9389741811403935, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4871096679109974, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9995628951345086, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3083901789248398, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4343494758539128, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0305337460712347, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.32399823312084985, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7433511095521176, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8291104498631278, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5442769332227024, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.25616936817729513, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3541428603218728, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7046567120635278, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3391746598331398, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5737637496968448, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.264690661872574, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.898899117559216, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1081581044255346, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13025942383839206, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7138915769564409, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9389741811403935, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.069809912686531, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.132887606906725, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5214050109583237, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8555699119125173, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0056736830260466, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4900796566834613, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.304430684092973, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37157604737499206, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8271102849602701, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5393146703290501, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.022088963580291, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3214997028782628, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.816712268920603, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6667002744031778, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.07114514227845, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9083668700567364, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.27403202890695244, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3952834290341909, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.42850392784720315, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1134850616463951, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20689066577898696, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1974070651879786, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5214050109583237, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9676068118088011, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0056736830260466, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4900796566834613, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.304430684092973, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9870786892033901, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8271102849602701, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0065822373989635, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.022088963580291, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3214997028782628, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.816712268920603, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.199539917513429, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.310492258130829, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6073347915027307, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3699995291562481, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3952834290341909, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.42850392784720315, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1134850616463951, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20689066577898696, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.01857968350245867, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5214050109583237, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.37327910146054766, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3943581612834004, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4900796566834613, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.466366478248762, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37157604737499206, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.013082393915631, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5393146703290501, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.4942768123607912, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.09990090452448952, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.816712268920603, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0799575343620873, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7976898701717294, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4767644399841275, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2267629067241335, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3952834290341909, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4912696242172012, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1134850616463951, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4522375797753117, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1974070651879786, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.215382995269341, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.342779934702628, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0056736830260466, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4900796566834613, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.304430684092973, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7692948972992929, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.44432188933488714, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5393146703290501, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.4942768123607912, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5166273205664902, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.816712268920603, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14296216609782797, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7976898701717294, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7011724274369544, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.27403202890695244, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6641237594016818, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7183783278075876, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1134850616463951, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.12612210505338978, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1974070651879786, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.558410051722812, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7137708283590193, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0056736830260466, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4900796566834613, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.304430684092973, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37157604737499206, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.956509227841984, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5393146703290501, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.022088963580291, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3214997028782628, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.816712268920603, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.663610450322732, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0279456841250854, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9083668700567364, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.27403202890695244, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3952834290341909, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5851787813263098, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1134850616463951, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.546505112045584, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.34751952902443467, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.8528367782678044, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8555699119125173, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0056736830260466, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4900796566834613, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.198944037583605, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20868510323909603, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0866054952692714, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1515778583637264, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.022088963580291, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3214997028782628, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.816712268920603, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.174016222542041, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.43636334313304004, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23544208341094475, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.27403202890695244, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09148958136223084, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9497898969202263, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1134850616463951, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.546505112045584, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1974070651879786, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5214050109583237, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6887961068093171, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1376752880598222, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1403603939536044, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.304430684092973, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37157604737499206, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8271102849602701, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5393146703290501, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.4942768123607912, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.19640156607701642, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6140259910395929, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0799575343620873, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.07114514227845, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9363005400310951, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.27403202890695244, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3952834290341909, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9924149840926496, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.24884712437814066, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20689066577898696, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2638783801516555, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5214050109583237, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.29201502308298455, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4821406460488418, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4900796566834613, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.558657356554996, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37157604737499206, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.44432188933488714, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1515778583637264, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.022088963580291, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3214997028782628, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.816712268920603, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.33948936738464564, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7857239359555506, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8048529576457394, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.27403202890695244, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3952834290341909, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1587283332217364, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.41265534273037013, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.12612210505338978, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6072777228848907, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.8528367782678044, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3025612511805853, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4227071350379794, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4900796566834613, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.304430684092973, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37157604737499206, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.44432188933488714, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1515778583637264, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.4942768123607912, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3214997028782628, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.816712268920603, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6667002744031778, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5127651975224403, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9363005400310951, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.37244273409405615, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09148958136223084, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5851787813263098, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1134850616463951, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.546505112045584, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2915360298272408, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5214050109583237, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5406514716915043, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0056736830260466, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4900796566834613, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.707237025351242, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37157604737499206, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.44432188933488714, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5393146703290501, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.4942768123607912, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3214997028782628, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.816712268920603, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0799575343620873, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7976898701717294, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9795396282895491, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6066938624672421, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3952834290341909, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8733269190285262, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1134850616463951, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.12612210505338978, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1974070651879786, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.8528367782678044, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8555699119125173, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0056736830260466, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4900796566834613, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.409430976774035, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37157604737499206, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0866054952692714, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1515778583637264, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.8177491192930564, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3214997028782628, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6371116045806388, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6667002744031778, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0258851175112567, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9083668700567364, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.27403202890695244, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09148958136223084, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3266896814788542, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1134850616463951, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.546505112045584, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1974070651879786, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.220737743940183, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1251958283740358, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.967775174699105, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4900796566834613, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.890170004618032, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37157604737499206, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8759666166097518, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1515778583637264, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.022088963580291, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8365978055090785, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.816712268920603, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6667002744031778, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5127651975224403, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.243121245327754, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1535051209493368, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09148958136223084, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5851787813263098, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1134850616463951, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.546505112045584, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.04478812034649951, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5214050109583237, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8555699119125173, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0056736830260466, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4900796566834613, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.304430684092973, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37157604737499206, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.44432188933488714, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5393146703290501, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.6105776016718147, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2508791863762746, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.816712268920603, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0799575343620873, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7976898701717294, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9363005400310951, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.27403202890695244, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3772283473938069, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7183783278075876, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1134850616463951, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.12612210505338978, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0552134553883588, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.1570892698514332, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8555699119125173, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0056736830260466, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4900796566834613, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.304430684092973, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44394424632702495, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.44432188933488714, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5393146703290501, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.4942768123607912, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3214997028782628, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.816712268920603, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0799575343620873, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.07114514227845, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9083668700567364, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.27403202890695244, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9116295083331015, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.028064449259307955, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6011746818673273, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.12612210505338978, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1974070651879786, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5214050109583237, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8555699119125173, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0056736830260466, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4900796566834613, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.7555786205910984, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37157604737499206, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6194035007532731, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5393146703290501, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.4942768123607912, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3483600016711922, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7803566348197865, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1161053257048341, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7976898701717294, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7824644655494283, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.27403202890695244, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0359358614164222, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7183783278075876, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1134850616463951, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2750440439870254, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1974070651879786, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.8528367782678044, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8555699119125173, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0056736830260466, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4900796566834613, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.066016439339068, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37157604737499206, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0866054952692714, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1515778583637264, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.022088963580291, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8997025643958464, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.816712268920603, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6667002744031778, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5127651975224403, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.675887397297206, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.27403202890695244, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09148958136223084, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8280249104375602, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.19481478653371187, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.546505112045584, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1974070651879786, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.8528367782678044, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8555699119125173, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0056736830260466, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4555244176138732, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.304430684092973, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8622112267588244, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.998210407510613, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.55724262804669, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.022088963580291, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0690175189093907, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.816712268920603, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6667002744031778, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9358822474524595, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9363005400310951, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.27403202890695244, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3952834290341909, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5851787813263098, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5113813457621359, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.546505112045584, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1974070651879786, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5214050109583237, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8555699119125173, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.296525563469256, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4900796566834613, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.304430684092973, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37157604737499206, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.44432188933488714, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5393146703290501, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7022038440735086, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3214997028782628, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.816712268920603, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.26635123874514877, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7976898701717294, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9363005400310951, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.27403202890695244, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3952834290341909, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.29949954013189456, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1134850616463951, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.12612210505338978, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2859030928947688, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.1242385203532272, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8555699119125173, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0056736830260466, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.23787478321760125, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.066016439339068, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37157604737499206, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8183412457979697, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1515778583637264, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.022088963580291, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5530009068159158, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.816712268920603, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0799575343620873, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5127651975224403, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9083668700567364, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.27403202890695244, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09148958136223084, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.44083884573332455, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1134850616463951, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.12612210505338978, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.02802321940897745, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8153405083759713, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.052497596882048, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0545606053204986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6255723305519767, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.846138076928073, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0881854085504423, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7763538848480052, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.08592481246461253, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7163903975746523, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.32315847743837817, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.03200712211449615, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5020407692187906, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7162230446003868, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8679101015476318, enabled: false}
      - {innovation: 14, source: 4, target: 7, weight: 1.4043356948607597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.235719956992931, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9768356689899231, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11030252333112897, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4308537533739566, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.005306244312288488, enabled: true}
      - {innovation: 24, source: 3, target: 11, weight: 0.9095225744166894, enabled: true}
      - {innovation: 25, source: 11, target: 7, weight: -0.3631898158031286, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8153405083759713, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8558559016261716, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0545606053204986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6255723305519767, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.080659918404352, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0881854085504423, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.8437610602531045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.08592481246461253, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18223136529530382, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.32315847743837817, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.03200712211449615, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7206239548600559, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7162230446003868, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8679101015476318, enabled: false}
      - {innovation: 14, source: 4, target: 7, weight: 1.4043356948607597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0631339012401444, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9768356689899231, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11030252333112897, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5353008271377018, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.005306244312288488, enabled: true}
      - {innovation: 24, source: 3, target: 11, weight: 0.9095225744166894, enabled: true}
      - {innovation: 25, source: 11, target: 7, weight: 0.8148274201217678, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8153405083759713, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8558559016261716, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0545606053204986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6255723305519767, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.61251523796356, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0881854085504423, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7763538848480052, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.08592481246461253, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7163903975746523, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38974120322137373, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.03200712211449615, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.34470296796885, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6401458678064292, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8679101015476318, enabled: false}
      - {innovation: 14, source: 4, target: 7, weight: 1.4043356948607597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0631339012401444, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.981882679128588, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11030252333112897, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8167718534676227, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.005306244312288488, enabled: true}
      - {innovation: 24, source: 3, target: 11, weight: 0.9095225744166894, enabled: true}
      - {innovation: 25, source: 11, target: 7, weight: 0.8148274201217678, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 11, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8153405083759713, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8558559016261716, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0545606053204986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6255723305519767, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.61251523796356, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0881854085504423, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7763538848480052, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.08592481246461253, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18223136529530382, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2617574518008403, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.03200712211449615, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.24395892922131557, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8796143041792215, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8679101015476318, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4043356948607597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.235719956992931, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.0743154082870063, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.21748067507409652, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7217929587839069, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3419495887645616, enabled: true}
      - {innovation: 24, source: 3, target: 11, weight: 0.9095225744166894, enabled: true}
      - {innovation: 25, source: 11, target: 7, weight: 0.8148274201217678, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8153405083759713, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8558559016261716, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2558624366128102, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6255723305519767, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.846138076928073, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0881854085504423, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.819640442483659, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.08592481246461253, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8540319196922648, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2617574518008403, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6099705916024077, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0195496904645955, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7162230446003868, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8679101015476318, enabled: false}
      - {innovation: 14, source: 4, target: 7, weight: 1.8174252472864145, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0631339012401444, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.617047611702578, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3957189397275056, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.27595039231622864, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.25633548615499097, enabled: true}
      - {innovation: 24, source: 3, target: 11, weight: 0.9095225744166894, enabled: true}
      - {innovation: 25, source: 11, target: 7, weight: 0.13053215789349437, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.884030022655096, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7950118965224697, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6933197124349837, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9250784238623644, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.536826681516139, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.29308595709061347, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1341924744888843, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.12580159041938213, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6230997492995638, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8861638734916779, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6674224286164648, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5020407692187906, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6278448205088707, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.9188813014866843, enabled: false}
      - {innovation: 14, source: 4, target: 7, weight: 1.1783711044587457, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.051640388731111, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.230099362196441, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1889806450447502, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.09155734095556473, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.005306244312288488, enabled: true}
      - {innovation: 24, source: 3, target: 11, weight: 0.9095225744166894, enabled: true}
      - {innovation: 25, source: 11, target: 7, weight: -0.8657406992399452, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9640704801863941, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7950118965224697, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6933197124349837, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9250784238623644, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.3754539650712374, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.43657872417281185, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1341924744888843, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.12580159041938213, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6230997492995638, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8861638734916779, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.811507498824725, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5020407692187906, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6278448205088707, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.4718818649504297, enabled: false}
      - {innovation: 14, source: 4, target: 7, weight: 1.1783711044587457, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.051640388731111, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.230099362196441, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1889806450447502, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.09155734095556473, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.005306244312288488, enabled: true}
      - {innovation: 24, source: 3, target: 11, weight: 0.9095225744166894, enabled: true}
      - {innovation: 25, source: 11, target: 7, weight: -0.6166895896873207, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
      - {id: 11, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8153405083759713, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9621145309462025, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8453375500465622, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6255723305519767, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9746482772558132, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0881854085504423, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7763538848480052, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07288367399787421, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18050946100014628, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2617574518008403, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4947042689604245, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7206239548600559, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8070008477389359, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8679101015476318, enabled: false}
      - {innovation: 14, source: 4, target: 7, weight: 1.4043356948607597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0631339012401444, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.6026549640371024, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3957189397275056, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7217929587839069, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.25633548615499097, enabled: true}
      - {innovation: 24, source: 3, target: 11, weight: 0.9095225744166894, enabled: true}
      - {innovation: 25, source: 11, target: 7, weight: 0.7821778583623088, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9640704801863941, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.052497596882048, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0545606053204986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6255723305519767, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.3754539650712374, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.29308595709061347, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7763538848480052, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.128375321024265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6230997492995638, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8861638734916779, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.811507498824725, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7452157925618421, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6278448205088707, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.4718818649504297, enabled: false}
      - {innovation: 14, source: 4, target: 7, weight: 1.4043356948607597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.40675396150341725, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.230099362196441, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11030252333112897, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4308537533739566, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.03852182402128147, enabled: true}
      - {innovation: 24, source: 3, target: 11, weight: 2.023997936251755, enabled: true}
      - {innovation: 25, source: 11, target: 7, weight: -0.10818396696971935, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8153405083759713, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.052497596882048, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1527232909764402, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1781629159777744, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.846138076928073, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.623270494643293, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7763538848480052, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.08592481246461253, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5871201473725136, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08993507173213869, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.32616561443397835, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5020407692187906, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8070008477389359, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8679101015476318, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4043356948607597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.235719956992931, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8408371615230563, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.14879626075896257, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4308537533739566, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4712445829199314, enabled: true}
      - {innovation: 24, source: 3, target: 11, weight: 0.9095225744166894, enabled: true}
      - {innovation: 25, source: 11, target: 7, weight: -0.3631898158031286, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8153405083759713, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.052497596882048, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0545606053204986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6255723305519767, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.846138076928073, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0881854085504423, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9957277330045797, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.08592481246461253, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7163903975746523, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.32315847743837817, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3208511152862156, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5020407692187906, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7162230446003868, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.2559687261994443, enabled: false}
      - {innovation: 14, source: 4, target: 7, weight: 1.4043356948607597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9104551718662628, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.230099362196441, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11030252333112897, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7295051856125302, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.005306244312288488, enabled: true}
      - {innovation: 24, source: 3, target: 11, weight: 0.6036794878511611, enabled: true}
      - {innovation: 25, source: 11, target: 7, weight: -0.31711350438223923, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8153405083759713, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0949193679399236, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8664308349235306, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6255723305519767, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.846138076928073, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0881854085504423, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.819640442483659, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.08592481246461253, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7163903975746523, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.32315847743837817, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.03200712211449615, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5020407692187906, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7162230446003868, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1063015355943975, enabled: false}
      - {innovation: 14, source: 4, target: 7, weight: 1.4043356948607597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4973332153443484, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.6833357243835025, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11030252333112897, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5476190055639554, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.005306244312288488, enabled: true}
      - {innovation: 24, source: 3, target: 11, weight: 0.9095225744166894, enabled: true}
      - {innovation: 25, source: 11, target: 7, weight: -0.1973619540171722, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9640704801863941, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7950118965224697, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6933197124349837, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9250784238623644, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.317325391354931, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.45705910913891745, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.597979861318958, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.12580159041938213, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6230997492995638, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8861638734916779, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2772186686981385, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14995595278823304, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6278448205088707, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.4718818649504297, enabled: false}
      - {innovation: 14, source: 4, target: 7, weight: 1.1783711044587457, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.051640388731111, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.230099362196441, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6273121065935849, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.09155734095556473, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.005306244312288488, enabled: true}
      - {innovation: 24, source: 3, target: 11, weight: 0.9095225744166894, enabled: true}
      - {innovation: 25, source: 11, target: 7, weight: -0.10818396696971935, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6075982396815385, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9017975137420264, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3126500872520448, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6255723305519767, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.846138076928073, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0881854085504423, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7763538848480052, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.08592481246461253, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18223136529530382, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2617574518008403, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.32616561443397835, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5035559162573326, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7162230446003868, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8679101015476318, enabled: false}
      - {innovation: 14, source: 4, target: 7, weight: 1.4043356948607597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.235719956992931, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9162025316572056, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.033831239151282944, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4308537533739566, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.005306244312288488, enabled: true}
      - {innovation: 24, source: 3, target: 11, weight: 0.9095225744166894, enabled: true}
      - {innovation: 25, source: 11, target: 7, weight: 0.8148274201217678, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8153405083759713, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5066842796314754, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0545606053204986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9250784238623644, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7317472151036082, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7593739254385556, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.819640442483659, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.08592481246461253, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3903527804416225, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.343401182468278, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.32616561443397835, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5020407692187906, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7217531180192387, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8679101015476318, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4043356948607597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0631339012401444, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.230099362196441, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11030252333112897, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.09155734095556473, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.49027735279252105, enabled: true}
      - {innovation: 24, source: 3, target: 11, weight: 0.8696340236165624, enabled: true}
      - {innovation: 25, source: 11, target: 7, weight: 0.8148274201217678, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.27194812933415446, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8558559016261716, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0545606053204986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6255723305519767, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.61251523796356, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0881854085504423, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7763538848480052, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.08592481246461253, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18223136529530382, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2617574518008403, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.32616561443397835, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.43057607850339, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8070008477389359, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8679101015476318, enabled: false}
      - {innovation: 14, source: 4, target: 7, weight: 2.2966925199543207, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7027780938321706, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.617047611702578, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3957189397275056, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.22980287772235608, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.25633548615499097, enabled: true}
      - {innovation: 24, source: 3, target: 11, weight: 0.9638142230622697, enabled: true}
      - {innovation: 25, source: 11, target: 7, weight: 0.8148274201217678, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9640704801863941, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1626028833430047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.277352645097448, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.684152983832292, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.3754539650712374, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.29308595709061347, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.819640442483659, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3377234276076601, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8540319196922648, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.32315847743837817, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.33972765857048765, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5020407692187906, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6278448205088707, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1063015355943975, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8334277367743728, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.051640388731111, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.230099362196441, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11030252333112897, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.09155734095556473, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.005306244312288488, enabled: true}
      - {innovation: 24, source: 3, target: 11, weight: 0.9095225744166894, enabled: true}
      - {innovation: 25, source: 11, target: 7, weight: -0.3679557906265877, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8153405083759713, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.109780091513297, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.277352645097448, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9982840010144494, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7202930404663825, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5792011917758844, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.819640442483659, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.08592481246461253, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.001434719160965, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5454743184338695, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.03200712211449615, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5020407692187906, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7162230446003868, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1063015355943975, enabled: false}
      - {innovation: 14, source: 4, target: 7, weight: 2.001483166260753, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9104551718662628, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.230099362196441, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.11269172457143936, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.09155734095556473, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.352100902064163, enabled: true}
      - {innovation: 24, source: 3, target: 11, weight: 0.9095225744166894, enabled: true}
      - {innovation: 25, source: 11, target: 7, weight: -0.3631898158031286, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8153405083759713, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8558559016261716, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0545606053204986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6255723305519767, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.61251523796356, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0881854085504423, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7763538848480052, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.952421954415571, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18223136529530382, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2617574518008403, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6649116880845443, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7206239548600559, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8070008477389359, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8679101015476318, enabled: false}
      - {innovation: 14, source: 4, target: 7, weight: 1.4043356948607597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0631339012401444, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.2434257333386585, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3957189397275056, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7217929587839069, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8541380747474117, enabled: true}
      - {innovation: 24, source: 3, target: 11, weight: -0.186431878890156, enabled: true}
      - {innovation: 25, source: 11, target: 7, weight: 0.8148274201217678, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
      - {id: 11, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9640704801863941, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.847490020716727, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0545606053204986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6255723305519767, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.0191897950605298, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7762906781722034, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7763538848480052, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.12580159041938213, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7163903975746523, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.32315847743837817, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5431278934906594, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5020407692187906, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7162230446003868, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1766468168117419, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1783711044587457, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.051640388731111, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.584246860920627, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1889806450447502, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.09155734095556473, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9722853558029783, enabled: true}
      - {innovation: 24, source: 3, target: 11, weight: 0.9095225744166894, enabled: true}
      - {innovation: 25, source: 11, target: 7, weight: -0.10818396696971935, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8153405083759713, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9627014454855601, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.277352645097448, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7741270333971935, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9710992318456935, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3286732815056455, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.819640442483659, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.08592481246461253, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8540319196922648, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0939499618149564, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8913840447640713, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7206239548600559, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8070008477389359, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8679101015476318, enabled: false}
      - {innovation: 14, source: 4, target: 7, weight: 1.3305539208680406, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0631339012401444, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.617047611702578, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11030252333112897, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.09155734095556473, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.005306244312288488, enabled: true}
      - {innovation: 24, source: 3, target: 11, weight: 0.9095225744166894, enabled: true}
      - {innovation: 25, source: 11, target: 7, weight: -0.3631898158031286, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8153405083759713, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.145581377936002, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.026752090218847, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6255723305519767, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.61251523796356, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0881854085504423, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7763538848480052, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.35348940893933567, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18223136529530382, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2617574518008403, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.32616561443397835, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7206239548600559, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8070008477389359, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8679101015476318, enabled: false}
      - {innovation: 14, source: 4, target: 7, weight: 1.4043356948607597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0631339012401444, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.617047611702578, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3957189397275056, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.32941799349403844, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.25633548615499097, enabled: true}
      - {innovation: 24, source: 3, target: 11, weight: 0.9095225744166894, enabled: true}
      - {innovation: 25, source: 11, target: 7, weight: 0.8148274201217678, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9640704801863941, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7950118965224697, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2366723043315035, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9250784238623644, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.362767608382163, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.29308595709061347, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1341924744888843, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.12580159041938213, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6230997492995638, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8861638734916779, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.811507498824725, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5020407692187906, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.21234227462027438, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.4718818649504297, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5195331464476964, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1185371558457395, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.776199217806881, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1889806450447502, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.09155734095556473, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4952958341964204, enabled: true}
      - {innovation: 24, source: 3, target: 11, weight: 0.8163709421809906, enabled: true}
      - {innovation: 25, source: 11, target: 7, weight: -0.10818396696971935, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.518774255113506, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7950118965224697, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6933197124349837, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9250784238623644, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.3754539650712374, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.29308595709061347, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1341924744888843, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21708417938762986, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6230997492995638, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8861638734916779, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.811507498824725, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5020407692187906, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6278448205088707, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.4718818649504297, enabled: false}
      - {innovation: 14, source: 4, target: 7, weight: 1.1783711044587457, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.051640388731111, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.230099362196441, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1889806450447502, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.09155734095556473, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.005306244312288488, enabled: true}
      - {innovation: 24, source: 3, target: 11, weight: 0.9095225744166894, enabled: true}
      - {innovation: 25, source: 11, target: 7, weight: -0.10818396696971935, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8153405083759713, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.052497596882048, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.244708475396529, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6255723305519767, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.846138076928073, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0881854085504423, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7763538848480052, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.08592481246461253, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6798391545473175, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.32315847743837817, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6059198125810595, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.06742459531945921, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7162230446003868, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.38284665195834533, enabled: false}
      - {innovation: 14, source: 4, target: 7, weight: 1.4043356948607597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.235719956992931, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5985658300391785, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5232385027440516, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4308537533739566, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.017712787753075485, enabled: true}
      - {innovation: 24, source: 3, target: 11, weight: 0.9095225744166894, enabled: true}
      - {innovation: 25, source: 11, target: 7, weight: -0.3631898158031286, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.859748966408866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15687033066455247, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6114954823212456, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.47131749743826407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5623286448830738, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.317025362724308, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8066383330888506, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03795848584412931, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6501586821779204, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4081964913774885, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26404413765797224, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14640369926078511, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03814155684499965, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1637966987658688, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5286688636068709, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.47488400029067696, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.44627100658218966, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.5445679094712315, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.004521187654963121, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0310248265760187, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.859748966408866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15687033066455247, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6285771990796005, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2773852214587904, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9832357897509632, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.36073413505283614, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8066383330888506, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3921596580937416, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7202961957565385, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2032552155068217, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26404413765797224, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.039818284220867556, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03814155684499965, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9390719343442262, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5286688636068709, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.39786385077501385, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16764148469088092, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1694456438625944, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.004521187654963121, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0310248265760187, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.859748966408866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.271832244094191, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7906489746366823, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1554149283355114, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5623286448830738, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8044994117438804, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4628926459764502, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.015004327769551185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6409543715728542, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4081964913774885, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26404413765797224, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.002199441214493475, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03814155684499965, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1637966987658688, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9428280612043369, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.47488400029067696, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16764148469088092, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1694456438625944, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.004521187654963121, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2430164735128684, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.859748966408866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15687033066455247, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6114954823212456, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1554149283355114, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5623286448830738, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.36073413505283614, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6436172795968993, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3477534200861814, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6501586821779204, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8174020508870368, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26404413765797224, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14640369926078511, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03814155684499965, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1637966987658688, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.18990537281308373, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.39786385077501385, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8218098857273022, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1694456438625944, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.14932379226821915, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0310248265760187, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3300108273017324, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.27967404741631896, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6114954823212456, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1554149283355114, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.407877442923619, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7651914656858202, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8066383330888506, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03795848584412931, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6501586821779204, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8174020508870368, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26404413765797224, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.47070203139589567, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03814155684499965, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.347601310911511, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.11898907825619076, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.39786385077501385, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.08763242754112247, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.5445679094712315, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.004521187654963121, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0310248265760187, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.859748966408866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15687033066455247, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6114954823212456, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3286018788846086, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5623286448830738, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.317025362724308, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8066383330888506, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03795848584412931, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6501586821779204, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9537651438005716, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26404413765797224, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.27170095962884266, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03814155684499965, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8749096665428695, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3377648832650537, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.47488400029067696, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.09020202240394187, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.5445679094712315, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.35904767751983796, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0310248265760187, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.859748966408866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15687033066455247, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6114954823212456, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3127366460573873, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8424046978978801, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.28983522339514567, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5256422492667383, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6683860507911611, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9815224993481761, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4081964913774885, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5123593914937166, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14640369926078511, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03814155684499965, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1637966987658688, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5840903792320223, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5509175663725181, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16764148469088092, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1694456438625944, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.004521187654963121, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7099757402391738, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.859748966408866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15687033066455247, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1757493405032995, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.21512678385858486, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5623286448830738, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9404933439295194, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8066383330888506, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6683860507911611, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6501586821779204, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08764871906365679, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26404413765797224, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14640369926078511, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03814155684499965, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1637966987658688, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5286688636068709, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.47488400029067696, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2697069181950106, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.5445679094712315, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.004521187654963121, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0310248265760187, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.859748966408866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15687033066455247, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4913186450625432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1554149283355114, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.016106823956941, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.36073413505283614, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8066383330888506, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1813594405115313, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6501586821779204, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8174020508870368, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26404413765797224, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14640369926078511, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03814155684499965, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4612822922133448, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5286688636068709, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.39786385077501385, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16764148469088092, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1694456438625944, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.03149065013391815, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.48954538123889735, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.859748966408866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15687033066455247, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7906489746366823, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1554149283355114, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1689570031150694, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.36073413505283614, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8066383330888506, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6683860507911611, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6156640164281981, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1482185806675878, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26404413765797224, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14640369926078511, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.12487284672968324, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6394808661053644, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5286688636068709, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.47488400029067696, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16764148469088092, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.013543753158127, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0332343245904347, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.496154764883555, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.859748966408866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15687033066455247, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6114954823212456, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1554149283355114, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5623286448830738, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.36073413505283614, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8066383330888506, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.18239916825669122, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6501586821779204, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9634280423739192, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26404413765797224, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14640369926078511, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03814155684499965, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1637966987658688, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5286688636068709, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.49976365486514274, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.20687487806329197, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.8670885744955616, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.004521187654963121, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2430164735128684, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.236737420173639, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15687033066455247, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6114954823212456, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.47131749743826407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5623286448830738, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.36073413505283614, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5874646247185473, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03795848584412931, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6501586821779204, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4081964913774885, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26404413765797224, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0137466780733209, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03814155684499965, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1637966987658688, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5286688636068709, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.08225945666567, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16764148469088092, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7062772664950159, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.08033442536916166, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5290488468611347, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.859748966408866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15687033066455247, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4684385032145084, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.47131749743826407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5623286448830738, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.317025362724308, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8066383330888506, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2329783523961228, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9815224993481761, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4081964913774885, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26404413765797224, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14640369926078511, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03814155684499965, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1637966987658688, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5286688636068709, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.21496414440356126, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.44627100658218966, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.142189785180697, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.16927928003085688, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0310248265760187, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.859748966408866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.37500015311201196, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9765412930526104, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.13247943415099347, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4791267013179232, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.28983522339514567, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5874646247185473, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2196595454606776, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9815224993481761, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5129133331169315, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.690688745536673, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14640369926078511, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03814155684499965, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9390719343442262, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5286688636068709, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6363359905026824, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2938280671416892, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5090565535026883, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.004521187654963121, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0310248265760187, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.859748966408866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15687033066455247, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4840511365611115, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.13247943415099347, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2743936537248334, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.36073413505283614, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5889087984083666, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2196595454606776, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5635648965977188, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5129133331169315, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26404413765797224, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6717280116720206, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03814155684499965, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7209490656786448, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.720997594948044, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6363359905026824, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16764148469088092, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1350920777353757, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5481860863312102, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0310248265760187, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.859748966408866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0969820060458721, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.696194183453763, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0992814341686183, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5623286448830738, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.050174165404193005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8066383330888506, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5415502625697123, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6501586821779204, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4081964913774885, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26404413765797224, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14640369926078511, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2967890219315382, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.179764004722414, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5897109484229612, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.47488400029067696, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.44627100658218966, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1694456438625944, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.03994796013352683, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0310248265760187, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.859748966408866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15687033066455247, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7082544368421362, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.13247943415099347, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5623286448830738, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.36073413505283614, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5874646247185473, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2196595454606776, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6501586821779204, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5129133331169315, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26404413765797224, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.039818284220867556, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03814155684499965, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9390719343442262, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5286688636068709, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6363359905026824, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16764148469088092, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1694456438625944, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.004521187654963121, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0310248265760187, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.859748966408866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15687033066455247, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9930128469063628, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1554149283355114, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8990011181017886, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.317025362724308, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8066383330888506, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3477534200861814, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6501586821779204, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8174020508870368, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26404413765797224, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14640369926078511, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03814155684499965, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1637966987658688, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.20674094579250135, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.47488400029067696, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.633054607851299, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1694456438625944, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.004521187654963121, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0310248265760187, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.859748966408866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15687033066455247, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6114954823212456, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1554149283355114, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5623286448830738, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8044994117438804, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5501738191925363, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6683860507911611, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2004446356627293, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9634280423739192, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26404413765797224, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14640369926078511, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.43138252795015725, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1637966987658688, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5286688636068709, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.47488400029067696, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16764148469088092, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1694456438625944, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.004521187654963121, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2430164735128684, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.859748966408866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15687033066455247, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6114954823212456, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06539429991904164, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4791267013179232, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.317025362724308, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6839679781396621, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6683860507911611, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7509496764394505, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9789165520215843, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26404413765797224, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.51335756143871, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03814155684499965, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1637966987658688, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5840903792320223, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.47488400029067696, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16764148469088092, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.9911868951691067, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7383844585448843, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7007412507251718, enabled: true}
species:
  - id: 40
    best_fitness: 10
    last_improved: 59
    created: 41
    members: [9900, 9901, 9902, 9903, 9904, 9905, 9906, 9907, 9908, 9909, 9910, 9911, 9912, 9913, 9914, 9915, 9916, 9917, 9982, 9983, 9984, 9985, 9986, 9987, 9990, 9991, 9996, 9998]
    representative:
      id: 9817
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.2136954206261419, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.2868806610308774, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.0542186120400938, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.170981912464424, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.31025731321082817, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.36073413505283614, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.4636084671219003, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.8334108643912497, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.4337168411672847, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.7522382228069425, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.7071437798670135, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.7799944894128635, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.6610090143112834, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.3113754124608293, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.5973747364425877, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.7127140017178762, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.16764148469088092, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.114617724055104, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.004521187654963121, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.0388969609484944, enabled: true}
  - id: 84
    best_fitness: 9.598939322597463
    last_improved: 93
    created: 81
    members: [9918, 9919, 9920, 9921, 9922, 9923, 9924, 9925, 9926, 9927, 9928, 9929, 9930, 9931, 9932, 9933, 9934, 9935]
    representative:
      id: 9836
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.9693598285813847, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.4343494758539128, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.0305337460712347, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.3119823449084855, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.7433511095521176, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.0377325088411322, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.4766888152973445, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.3459719798522439, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.4811964422459881, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.7046567120635278, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.07733538323223504, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.5737637496968448, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.6802622319426218, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.898899117559216, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.5354329791750645, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.13025942383839206, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.7138915769564409, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.9389741811403935, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.069809912686531, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.257642165323573, enabled: true}
  - id: 89
    best_fitness: 10
    last_improved: 85
    created: 84
    members: [9936, 9937, 9938, 9939, 9940, 9942, 9943, 9944, 9945, 9946, 9947, 9948, 9949, 9950, 9951, 9952, 9953, 9954]
    representative:
      id: 9850
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.413124345539264, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.1339252062433995, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.7589433454046526, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.4900796566834613, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -4.789281680060052, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.22261309527622955, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.189462915426498, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.835954616209614, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.8332797786702658, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.12706292548196982, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.4982571999632932, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.16334368871111468, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.0214914296291138, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.99220143349363, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.35918988129484053, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.3025648974158889, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.13441275192053626, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.8930993037572008, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.20689066577898696, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.7543802418684903, enabled: true}
  - id: 96
    best_fitness: 10
    last_improved: 91
    created: 91
    members: [9955, 9956, 9957, 9958, 9959, 9960, 9961, 9962, 9963, 9964, 9965, 9966, 9967, 9968, 9969, 9970, 9971, 9972, 9973, 9974, 9975, 9976, 9977, 9978, 9979]
    representative:
      id: 9868
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sine}
        - {id: 11, kind: hidden, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.9640704801863941, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.7950118965224697, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.0545606053204986, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.9250784238623644, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -3.3754539650712374, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.9415361761692875, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.1567020877519398, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.2972015168387208, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.7163903975746523, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.32315847743837817, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.4263429235486567, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.5020407692187906, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.3270386856867155, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.851684925507399, enabled: false}
        - {innovation: 14, source: 4, target: 7, weight: 1.4043356948607597, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.235719956992931, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 3.230099362196441, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.1889806450447502, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.4308537533739566, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.005306244312288488, enabled: true}
        - {innovation: 24, source: 3, target: 11, weight: 0.7053958735748941, enabled: true}
        - {innovation: 25, source: 11, target: 7, weight: -0.3631898158031286, enabled: true}
  - id: 102
    best_fitness: 9.90040042581449
    last_improved: 98
    created: 96
    members: [9980, 9981, 9988, 9989, 9992, 9993, 9994, 9995, 9997, 9999]
    representative:
      id: 9874
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: gaussian}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.859748966408866, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.15687033066455247, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.6114954823212456, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.1554149283355114, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.5623286448830738, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.36073413505283614, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.8066383330888506, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.6683860507911611, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.042535660652564, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.4081964913774885, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.26404413765797224, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.14640369926078511, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.03814155684499965, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.6778251335394254, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.1305761019872742, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.47488400029067696, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.16764148469088092, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.982682209255172, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.004521187654963121, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.0310248265760187, enabled: true}
  - id: 108
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9941]
    representative:
      id: 9941
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.8528367782678044, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.8555699119125173, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.0056736830260466, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.4900796566834613, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -3.198944037583605, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.20868510323909603, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.0866054952692714, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.1515778583637264, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -3.022088963580291, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.3214997028782628, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.816712268920603, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.174016222542041, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.43636334313304004, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.23544208341094475, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.27403202890695244, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.09148958136223084, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.9497898969202263, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.1134850616463951, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.546505112045584, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.1974070651879786, enabled: true}
champion:
  fitness: 10
  generation: 3
  genome:
    id: 318
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.28516154788738746, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.106175422640588, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.82844818724482, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.08411175106493196, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4977549522374487, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5007952679147507, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.03312630143007844, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.27844692489196565, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.05125130087709895, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8341531290379061, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.07954774095780515, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.744707603533058, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1774208635439575, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.052774100470528884, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.14144986007808158, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.527992999290156, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3776446251610376, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9922700335961634, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4787917834955983, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6384009441183982, enabled: true}
history:
  - [0, 1.004687239705727, 0.019776729133075977, 0.13520580681514438, 0, 1, 3, 6, 20, 0]
  - [1, 6.30239669948938, 0.12808439895907353, 0.7156836614686554, 0, 118, 5, 6, 20, 0]
  - [2, 6.30239669948938, 0.14619637860738866, 0.7671810533852396, 0, 200, 6, 6, 20, 0]
  - [3, 10, 0.6209818732526753, 1.7408181464848373, 0, 318, 3, 6, 20, 0]
  - [4, 10, 1.1194555861229338, 1.8945320222603765, 0, 400, 2, 6, 20, 0]
  - [5, 10, 1.1468955017330984, 1.9352953996117002, 0, 500, 3, 6, 20, 0]
  - [6, 10, 1.5927189565719977, 2.6773560223151542, 0, 600, 3, 6, 20, 0]
  - [7, 10, 1.2147984576901398, 2.3875200075049143, 0, 700, 4, 6, 20, 0]
  - [8, 10, 0.987898801170589, 2.0313113639069185, 0, 830, 5, 6, 20, 0]
  - [9, 10, 1.0023075159075787, 1.6999992090231537, 0, 900, 5, 6, 20, 0]
  - [10, 10, 1.1424280294292428, 1.8612625632137245, 0, 1000, 4, 6, 20, 0]
  - [11, 10, 0.875537965184261, 1.7172954749769342, 0, 1100, 4, 6, 20, 0]
  - [12, 10, 1.0277215016099763, 2.1169694295853554, 0, 1200, 5, 6, 20, 0]
  - [13, 10, 1.9109295897261338, 3.0075372297898424, 0, 1300, 5, 6, 20, 0]
  - [14, 10, 2.1516232921779017, 3.057972689122434, 0, 1400, 6, 6, 20, 0]
  - [15, 10, 1.7562604428554318, 3.006058429242574, 0, 1511, 6, 6, 20, 0]
  - [16, 10, 1.7485700937202564, 3.0056867136133616, 0, 1600, 6, 6, 20, 0]
  - [17, 10, 2.078060791149213, 3.0336272266720887, 0, 1700, 5, 6, 20, 0]
  - [18, 10, 2.079822321562628, 3.2299446887698307, 0, 1800, 4, 6, 20, 0]
  - [19, 10, 2.2901130795554505, 3.1222586088724733, 0, 1900, 5, 6, 20, 0]
  - [20, 10, 2.4649345362886224, 3.1367558063079692, 0, 2000, 5, 6, 20, 0]
  - [21, 10, 2.447813535423282, 2.9985148788605085, 0, 2100, 5, 6, 20, 0]
  - [22, 10, 2.2963291241057746, 3.1720005837875753, 0, 2200, 7, 6, 20, 0]
  - [23, 10, 1.8986739891505235, 3.0176525130973197, 0, 2300, 6, 6, 20, 0]
  - [24, 10, 2.0486673907221107, 3.2066136568096577, 0, 2400, 6, 6, 20, 0]
  - [25, 10, 2.251433059272709, 3.2725506600431364, 0, 2500, 7, 6, 20, 0]
  - [26, 10, 1.9198657093530058, 2.883567358846312, 0, 2600, 8, 6, 20, 0]
  - [27, 10, 2.5272041938045966, 3.2737234544726936, 0, 2700, 7, 6, 20, 0]
  - [28, 10, 2.1054341175072824, 3.122177294979757, 0, 2800, 9, 6, 20, 0]
  - [29, 10, 2.254729633460542, 3.190671314792978, 0, 2900, 9, 6, 20, 0]
  - [30, 10, 2.978332113059983, 3.276921586225517, 0, 3000, 5, 6, 20, 0]
  - [31, 10, 1.9900621275563817, 2.9054758849647824, 0, 3100, 4, 6, 20, 0]
  - [32, 10, 1.913579367790138, 2.963906883498191, 0, 3200, 6, 6, 20, 0]
  - [33, 10, 2.297874994094639, 3.0736092629138185, 0, 3300, 6, 6, 20, 0]
  - [34, 10, 2.371357030292496, 3.334064036615125, 0, 3400, 6, 6, 20, 0]
  - [35, 10, 1.8728717137603408, 2.8185250008248506, 0, 3500, 7, 6, 20, 0]
  - [36, 10, 2.185310508924478, 2.988055760024488, 0, 3600, 6, 6, 20, 0]
  - [37, 10, 2.32112635218402, 3.0888101756451802, 0, 3700, 5, 6, 20, 0]
  - [38, 10, 2.1058784893513187, 3.0759879506250036, 0, 3800, 6, 6, 20, 0]
  - [39, 10, 2.2181779228191654, 2.9934145290646845, 0, 3900, 7, 6, 20, 0]
  - [40, 10, 2.621467837314331, 3.3269484064592807, 0, 4000, 10, 6, 20, 0]
  - [41, 10, 1.9667093741957316, 2.875481309422544, 0, 4100, 9, 6, 20, 0]
  - [42, 10, 2.194435393321297, 2.9266333910797533, 0, 4200, 8, 6, 20, 0]
  - [43, 10, 2.226570923601734, 2.93824523554904, 0, 4300, 9, 6, 20, 0]
  - [44, 10, 2.544125112377939, 3.2221994966606715, 0, 4400, 12, 6, 20, 0]
  - [45, 10, 2.3391680120229457, 3.1638492336192385, 0, 4500, 10, 6, 20, 0]
  - [46, 10, 2.2015126132025733, 3.046559407746345, 0, 4600, 9, 6, 20, 0]
  - [47, 10, 2.592086871677499, 2.9298738571300755, 0, 4700, 7, 6, 20, 0]
  - [48, 10, 2.6248548339265825, 3.124473854491643, 0, 4800, 5, 6, 20, 0]
  - [49, 10, 2.313555894721855, 3.035094013777957, 0, 4900, 5, 6, 20, 0]
  - [50, 10, 2.2915755687598756, 3.135839462547755, 0, 5000, 5, 6, 20, 0]
  - [51, 10, 1.9142923162367964, 2.82884716151803, 0, 5100, 8, 6, 20, 0]
  - [52, 10, 2.0097538827812884, 2.8058584806032654, 0, 5200, 6, 6, 20, 0]
  - [53, 10, 1.971288552201458, 2.8196569241353653, 0, 5300, 7, 6, 20.01, 0.01]
  - [54, 10, 2.206305407610442, 2.8124403305718406, 0, 5400, 6, 6, 20, 0]
  - [55, 10, 1.6008128241999584, 2.4368941746562025, 0, 5500, 6, 6, 20, 0]
  - [56, 10, 2.0410872681246857, 2.4908800655715178, 0, 5600, 7, 6, 20, 0]
  - [57, 10, 1.5984126250892998, 2.4254614312255396, 0, 5700, 10, 6, 20, 0]
  - [58, 10, 1.7818043617104957, 2.7320212528077406, 0, 5800, 11, 6, 20, 0]
  - [59, 10, 2.0852772165377083, 2.993665399667484, 0, 5900, 8, 6, 20.02, 0.02]
  - [60, 10, 1.824406778021561, 2.856418274962055, 0, 6000, 10, 6, 20.11, 0.11]
  - [61, 10, 1.9164737801895821, 2.8502185668790685, 0, 6100, 10, 6, 20.05, 0.05]
  - [62, 10, 2.5627633377695878, 3.1773537199952666, 0, 6200, 9, 6, 20.08, 0.08]
  - [63, 10, 2.3942587744507917, 3.205751158524372, 0, 6300, 9, 6, 20.11, 0.07]
  - [64, 10, 2.6649634404136036, 3.30360671185196, 0, 6400, 10, 6, 20.11, 0.09]
  - [65, 10, 2.2993420475239987, 3.042653876691101, 0, 6500, 10, 6, 20.11, 0.11]
  - [66, 10, 2.1372418752115463, 2.8756623135514916, 0, 6600, 10, 6, 20.17, 0.13]
  - [67, 10, 1.9120800863885308, 2.820317363835854, 0, 6700, 9, 6, 20.13, 0.09]
  - [68, 10, 2.507441871258206, 3.2258308790791346, 0, 6800, 9, 6, 20.12, 0.12]
  - [69, 10, 2.1816550697279773, 2.9685864706508815, 0, 6900, 8, 6, 20.15, 0.13]
  - [70, 10, 2.3276220569889623, 2.8768414587779914, 0, 7000, 10, 6, 20.18, 0.14]
  - [71, 10, 2.1836165355773574, 2.9286263550029235, 0, 7100, 8, 6, 20.19, 0.16]
  - [72, 10, 2.0769019628402217, 3.192109270424782, 0, 7200, 9, 6, 20.09, 0.09]
  - [73, 10, 2.7680355442845386, 3.339681515242592, 0, 7300, 9, 6, 20.13, 0.11]
  - [74, 10, 2.693235514625978, 3.1658687677818134, 0, 7400, 8, 6, 20.19, 0.15]
  - [75, 10, 2.286411766049751, 2.9482733304259776, 0, 7500, 9, 6, 20.14, 0.13]
  - [76, 10, 1.9527376614160241, 3.213173939045979, 0, 7600, 9, 6, 20.15, 0.12]
  - [77, 10, 2.498938448909455, 3.076699401048758, 0, 7700, 6, 6, 20.27, 0.24]
  - [78, 10, 1.9784908538034045, 2.919593520368954, 0, 7800, 5, 6, 20.3, 0.26]
  - [79, 10, 2.2410511484235585, 3.1093506348395925, 0, 7900, 5, 6, 20.28, 0.2]
  - [80, 10, 2.102532637705562, 2.804657218333264, 0, 8000, 7, 6, 20.2, 0.14]
  - [81, 10, 2.368747270570067, 3.256323363698778, 0, 8100, 9, 6, 20.23, 0.2]
  - [82, 10, 2.142145707113105, 2.860270971085802, 0, 8200, 9, 6, 20.21, 0.19]
  - [83, 10, 1.7625005114447814, 2.7105984396935217, 0, 8300, 9, 6, 20.18, 0.14]
  - [84, 10, 2.215923232910476, 2.7881256294407177, 0, 8400, 8, 6, 20.18, 0.16]
  - [85, 10, 1.8670827865845365, 2.6900038747814423, 0, 8500, 9, 6, 20.35, 0.31]
  - [86, 10, 1.9915101737331937, 2.8244254841807215, 0, 8600, 6, 6, 20.27, 0.22]
  - [87, 10, 1.9154460024684485, 2.6929025946781273, 0, 8700, 6, 6, 20.38, 0.28]
  - [88, 10, 1.9039130359942258, 2.7675916428449097, 0, 8800, 6, 6, 20.22, 0.19]
  - [89, 10, 1.6544362826664558, 2.553646349163899, 0, 8900, 7, 6, 20.6, 0.55]
  - [90, 10, 1.9580706702766775, 2.6831496611621386, 0, 9000, 5, 6, 20.3, 0.29]
  - [91, 10, 2.287202930118891, 3.071634200871598, 0, 9100, 8, 6, 20.17, 0.15]
  - [92, 10, 2.631026174123895, 2.9846975782665393, 0, 9200, 10, 6, 20.37, 0.37]
  - [93, 10, 2.2322260559469593, 3.109524280208705, 0, 9300, 7, 6, 20.3, 0.28]
  - [94, 10, 1.8120630661958241, 2.827724174769896, 0, 9400, 6, 6, 20.18, 0.17]
  - [95, 10, 1.8539902589389388, 2.7507978534109347, 0, 9500, 6, 6, 20.38, 0.33]
  - [96, 10, 1.847982883540825, 2.7822683681829816, 0, 9600, 9, 6, 20.29, 0.24]
  - [97, 10, 2.791841805940787, 3.281875893581707, 0, 9700, 7, 6, 20.12, 0.11]
  - [98, 10, 2.1796043637362295, 3.059056793697293, 0, 9800, 7, 6, 20.2, 0.17]
# checksum fnv1a64 f7044555323f07e0
