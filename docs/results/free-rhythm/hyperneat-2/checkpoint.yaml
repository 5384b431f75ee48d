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

rng: 9147965137946180473 15396362252527737511 15337965901621438132 8702758272589000575 1219716988102429255 13262866184445391940 1585729121709509715 8402571853581551148 9843236898204461488 11607610355574848126 13654011790327133774 16184563270036689771 13658964293023461797 8650941229212790836 11651240277725989920 15114406459926886779 1910689616199116987 6423757741199437344 16202892108457878813 1762225882953548808 10831411767808874819 6364143090277036644 13729033511182851999 6757807486185426344 12669499526978955791 12726122455203249847 15002296495714035713 9612770851870441273 15268847610561383145 7474131313385911597 11026720020919506010 16470920708637777952 3906869727276191929 14776313793944220352 17227874282809882930 154583120755170508 17755072414234699206 3908276571461282134 14549785846831960003 17031025050903401218 16492666908215611829 4914689148840876187 3578969418919890345 230775584698536561 4147970701553581495 291281870757009374 1991718534603527989 11292669904057508983 12290502910955612840 2688687264439184142 16550980386786221540 6535106949338517681 11401493092850212979 1626064118434818866 10780115159036521226 8394551235061199884 15928181085390379111 6168978561711297543 11144551838622356913 17844232444966377350 9541000045392632637 11306318038069185016 1803544846678112060 15955103083132401004 6618783647324406461 2414270873162354951 14461158572778786808 8654838014688344085 3156642232768871431 11733554227339727830 18427570566996402726 16090171815153015694 8706521565096046032 14415743269238307516 2890298919459315904 3631675575714070537 9205682797832931261 8109606924483793158 15394822398504759230 985408384537398202 15524813959618511930 9977507834991422174 7664268074731167845 10192864188834801048 8453082971212617095 13735446349488444541 17788670884047777756 8618342742831780583 11287828949089984555 16691439542655633379 93273617167625896 13468101200935097157 5804006960136041321 2936611280206490018 4656294983358539421 12823759322173514450 16726832378698447950 13405593449598601696 6088879232507334961 3119360149112313752 11478006947056882104 15100312416557191101 14091083482248454183 5574075318406232066 10744448604619056347 15736710558969887807 10011138553369306503 15809326691684610991 15052125161501013501 18255115669635483866 5598256588259873242 14731772880648587094 10100355389340573176 2110162381178428767 12140552104511634409 2537199562307057847 7481988666553229159 9849924060509915874 2705566905515369063 15203219596437913760 9370641351515626276 7730624511426836764 10646885477292815383 12417573647704679534 17289911843065474128 2466652291258006155 4057202140271000228 4651420228631216027 17000189669025086633 14534332840811996681 6209617122088066787 16768694742379835327 7502452753400355294 14265670424247581243 2553577299585305091 16701953804925641565 12467281744945241398 16799875191706412999 2402585116736434892 14915329588571833202 13378556808599888128 4601645193563435855 18129710106616963094 10167442219539900353 7962304514182324257 2536987809676909524 1388116414587518001 8694679259463954391 8335842608688223116 13216311928720132514 950845103336614187 60604609974023665 5958310927970843595 8431139880576912971 16223177416943241868 4049338714544720766 12734686008694081023 7475529118606151729 2041492240194299893 7874573882529576855 13089657169829832938 16318012016086176766 9849221410331751602 15201374382373134001 2046270375634973128 894764129472789034 9270899845627159197 11281151158370876847 17029170141321698442 4085048282460544728 1401524690804076594 6157321839027246215 16595471577579493890 18110000031330815528 10964680852787081419 834704272451420274 10097523137100864234 15682093522950525184 9104897274432701737 15590698635438553031 17773541251350322144 7248628824942055965 16133076628561350210 12182071261404030118 5643114991960445707 13676242370345161280 5943381881100949028 1662725552685328505 1097009478751480957 316640125710518890 11124300581649349933 13011314258975179152 8913593559017443389 16913189955461265338 10796715918158895854 15349309873888430600 5593139852507952983 3411218839941480962 15331803685261111336 5862869623681864536 4892262990264131737 10549306977252199933 17705315090842083410 16820704902083019080 17549926558259350028 14782033676195065830 9173395929064767997 8648522843376330751 9021909688845584829 1266446737453626033 663041308128466301 15064002214946107786 1506526239821631220 6994860100036473461 12032646713362280700 10365196313591050927 8063665021834521323 13631910951285989212 12840090494958906186 1172159579842225497 17771412855789281086 13248857773731248769 5451447048614951942 293972478786779672 9366682216175116301 18432472324677550574 4777965589305927926 8039245544079516807 15652814131215565940 1336101344437594307 2622179117753672470 3614716858407278782 11003396155446036469 16178649962704584609 10799053341271683845 5163134287090951414 6487376960323899934 12627924444414665815 11432819036244410313 13560176034350586050 2768622280669674779 15875939024236648786 3038260361923079908 16400350287660827198 10935301507420863957 4949168514802910143 4528107105922362917 4027407049060063854 9981365138355244053 2852741671608232282 17965199688682448084 16449230276744736992 7311090674692760765 17365298237692482957 3272048055019008989 2108214043184869460 9380730234984686645 15266022026917256769 16923797568914638172 14750222337788711863 9472128685731758602 16621614646917572834 126367427296451877 1395731216201421889 16248007920786945549 14421509047335724144 14974594274483728184 10091040246646089869 13260422531527414108 16459791148741093030 1337668194208834688 13944605122903547726 3477852132781256627 9179654603885705351 1194080603956299418 10930697917511361681 4663051217122624966 2392425617811422691 1739549176050651360 4588509027856055701 17498213991158776221 1754899206118474645 6623992344123091826 4486058080436359837 6516938610420224975 11824389784444558714 2853622444115037504 8726436290525170304 11664136996192979754 11334960369495045129 17805913394810804412 11634560641965487170 1702717547756252833 14770105088974208409 12983476693266154270 3619790941925052939 12629265324405158929 17413727121756634438 17501624325125292141 10307661045114517459 1090602281159267093 8930759448523049256 2157481065080941036 7712421631218290801 14757917768153999673 12009212498848587935 17497940541964218418 18302112223404202177 4516633481193991465 1190874145165320991 14259015330613431843 13790546266053340971 18
next_genome_id: 10100
next_species_id: 45
threshold: 6
innovations:
  next_node: 13
  next_innovation: 22
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 12], [1, 5, 1], [1, 6, 6], [1, 10, 16], [2, 5, 2], [2, 6, 7], [2, 12, 20], [3, 5, 3], [3, 6, 8], [3, 9, 14], [3, 11, 18], [4, 5, 4], [4, 6, 9], [7, 5, 11], [8, 6, 13], [9, 5, 15], [10, 5, 17], [11, 6, 19], [12, 6, 21]]
  splits: [[0, 5, 7], [0, 6, 8], [1, 5, 10], [2, 6, 12], [3, 5, 9], [3, 6, 11]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.8349396779880336, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.747900029939234, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.06929579273632641, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.525367481809263, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.20478223977889876, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.03174940429211748, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.09280157688744378, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.34963113639044013, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8018852823667917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1500586982249564, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.93692096436797, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3380178147235944, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8787724324497128, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.776262404227034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.29695441840958403, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.03174940429211748, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0884365038483168, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.35222591063737657, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.43055789860933, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.31171597856001354, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.955986182749155, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.865813509914024, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.06929579273632641, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.329698308774069, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4969775190847181, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5216158879713139, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.9206671798262958, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5008678299967096, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1796120076601362, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1500586982249564, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.93692096436797, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.672108382581708, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8787724324497128, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.349645643528129, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4269878204437136, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.03174940429211748, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0342065310679314, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.35222591063737657, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.43055789860933, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.31171597856001354, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.8102391765336776, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.530492787455034, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8301163311431703, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.776262404227034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.20478223977889876, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5412692629583955, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.5509949206419327, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7594731095373256, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.766605963433268, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16225679006974006, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.7918263079926824, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.530492787455034, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1258503064699383, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.8637953866589934, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.17622466036072248, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2977419993572176, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -1.0152505240719054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12270721182365721, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.766605963433268, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16225679006974006, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.93692096436797, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5086457380305796, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.26768284165196315, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.776262404227034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.18996943413976253, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.03174940429211748, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0342065310679314, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.08774876952072211, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2200768741287844, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.04425616273475724, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.103712872747968, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3380178147235944, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.36897132413182493, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.072558204701883, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6639641499828943, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.19997306803042403, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9851881924711325, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.08774876952072211, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8167175566460065, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.35876093139513354, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.3813795359135117, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3380178147235944, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.26768284165196315, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.776262404227034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3521727583174501, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.19997306803042403, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.36609639589074955, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5241413953812519, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.164785180071149, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16225679006974006, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.8102391765336776, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.530492787455034, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3501439696434284, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.8637953866589934, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.053324321462909996, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2977419993572176, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.2789104653353185, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12270721182365721, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.766605963433268, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2556283900521513, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.8349396779880336, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.747900029939234, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.06929579273632641, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.525367481809263, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.20478223977889876, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.03174940429211748, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.09280157688744378, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.34963113639044013, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8018852823667917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6595340568859589, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.3813795359135117, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6171370601254536, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.019750666631313, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.979893482378019, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4969775190847181, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.01277990735439679, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 1.0342065310679314, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07338226426079764, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9222033255675164, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16225679006974006, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6461255159420314, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5212750691389794, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8100242981075358, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.439048334998139, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5654625736106649, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8329274397807493, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 1.18747348569001, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.35222591063737657, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3880010487041892, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.952164968208525, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6085802788702912, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.10448306564451526, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8787724324497128, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.7359593487348652, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4269878204437136, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.03174940429211748, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 1.081901727675301, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.05458054138770019, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.43055789860933, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.31171597856001354, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7587015784254659, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.530492787455034, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.17438705644841246, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.439048334998139, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5654625736106649, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8329274397807493, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.4830208462823325, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6990231839741448, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.633780079400805, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16225679006974006, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8059255064546821, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.747900029939234, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5745054488400555, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.776262404227034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.150442287594013, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.03174940429211748, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36609639589074955, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5241413953812519, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8499069847262366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1500586982249564, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.33892510067103, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.10448306564451526, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.36897132413182493, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.776262404227034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6770862642722935, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3387892042977587, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.13739362119253543, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07963361344229578, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4604640053210687, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1583265019625037, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6639047238094702, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16081776886263457, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.523614582473183, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22247194206021925, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4505309147483407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.48200160129443104, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.14915600172805246, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5382489373961373, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.43055789860933, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16225679006974006, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6639047238094702, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.054802592115145536, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2061461282641206, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7632190181199909, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8769508960080963, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.48200160129443104, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.14915600172805246, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.33939019594794784, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.43055789860933, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16225679006974006, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8407138903771886, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.10448306564451526, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.36897132413182493, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22247194206021925, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8769508960080963, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.48200160129443104, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.08762305864154239, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.33939019594794784, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.055968913957762, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3949544932612027, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9132297540992955, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3762740274676632, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.36897132413182493, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22247194206021925, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.024093637808633384, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.48200160129443104, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.14915600172805246, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.33939019594794784, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.43055789860933, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6525542805188418, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6639047238094702, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.10448306564451526, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.36897132413182493, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22247194206021925, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8769508960080963, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.48200160129443104, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.6628489512602533, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2787012185655634, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3958618642382397, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16225679006974006, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.09357606646521366, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3715562369311294, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2080104635026525, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22247194206021925, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8769508960080963, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.448610841187589, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.14915600172805246, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.33939019594794784, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.43055789860933, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9496166458063205, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6639047238094702, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.10448306564451526, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.36897132413182493, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22247194206021925, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8769508960080963, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.48200160129443104, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.920232889696648, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.33939019594794784, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.0013673273287846, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16225679006974006, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6639047238094702, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.10448306564451526, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.36897132413182493, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22247194206021925, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8769508960080963, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.48200160129443104, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.14915600172805246, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.33939019594794784, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.43055789860933, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16225679006974006, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6639047238094702, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.10448306564451526, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.36897132413182493, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.31556338553960006, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9565988389717418, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.48200160129443104, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.14915600172805246, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.33939019594794784, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3842613097062226, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16225679006974006, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6639047238094702, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5869782207895797, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.643460743849974, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22247194206021925, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.06406653158698294, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.584373243841264, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.14915600172805246, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.33939019594794784, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.43055789860933, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.016783983541104053, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6639047238094702, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.10448306564451526, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.36897132413182493, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22247194206021925, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8769508960080963, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.48200160129443104, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.1012801926109553, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.33939019594794784, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.43055789860933, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16225679006974006, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8201957738255635, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.32614165187889055, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7320209781441194, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22247194206021925, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8769508960080963, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7286542603266651, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.14915600172805246, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.33939019594794784, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8064457966332583, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2505600412559831, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6639047238094702, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4665627289318973, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.36897132413182493, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22247194206021925, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8769508960080963, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.48200160129443104, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.5001156799715517, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.33939019594794784, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.43055789860933, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6139344706523253, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6639047238094702, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.10448306564451526, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.36897132413182493, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22247194206021925, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8769508960080963, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8148996911520627, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.15116983264736011, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.33939019594794784, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.43055789860933, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.17304408660736256, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8766100772538372, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6159411712738834, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.36897132413182493, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22247194206021925, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8769508960080963, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7560905334049495, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.14915600172805246, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.33939019594794784, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.43055789860933, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16225679006974006, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6639047238094702, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.10448306564451526, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.36897132413182493, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22247194206021925, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8769508960080963, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.48200160129443104, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.00480416137237602, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.33939019594794784, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.43055789860933, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16225679006974006, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6639047238094702, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.04341759588809313, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.36897132413182493, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22247194206021925, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4862807014476619, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.48200160129443104, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.5713278665071423, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.33939019594794784, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.43055789860933, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16225679006974006, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.194685983152047, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.44760033765544494, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.36897132413182493, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22247194206021925, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8769508960080963, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.48200160129443104, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.14915600172805246, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.33939019594794784, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.43055789860933, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2764520080689548, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6639047238094702, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2864705633975951, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.41034010422588635, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22247194206021925, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8769508960080963, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.48200160129443104, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.14915600172805246, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2733589266726652, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.43055789860933, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16225679006974006, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6639047238094702, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.10448306564451526, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6134005876215625, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22247194206021925, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8769508960080963, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.03238713557946926, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.14915600172805246, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.33939019594794784, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8945742096834494, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16225679006974006, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6639047238094702, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6877595574781016, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.36897132413182493, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.628572933451299, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0440573508857445, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.48200160129443104, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.14915600172805246, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.33939019594794784, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.43055789860933, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16225679006974006, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.902694012874534, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.10448306564451526, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.571573659400307, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22247194206021925, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.006329321952158, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7332741183796185, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.14915600172805246, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.33939019594794784, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.43055789860933, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4737611252042996, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6639047238094702, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.10448306564451526, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.36897132413182493, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.02837785229059417, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5625931767189556, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.48200160129443104, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.14915600172805246, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.33939019594794784, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.29058795692355, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16225679006974006, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.007676710021887, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3600328692603265, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.231001856460085, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.5764290553202827, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.20515882663591445, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5586516714172676, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.6814146225393374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.490896516980049, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2927696623419467, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.766025707284018, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3837581277356663, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3600328692603265, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.231001856460085, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.5764290553202827, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.20515882663591445, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5586516714172676, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.6814146225393374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3721876926755336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2927696623419467, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.766025707284018, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3837581277356663, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3600328692603265, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.231001856460085, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.5764290553202827, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.20515882663591445, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.23649869865535567, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.7077175150782067, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.34057468035583577, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2927696623419467, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.766025707284018, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.7568009817726122, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11218411080781454, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5284728453704486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.5764290553202827, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.20515882663591445, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5586516714172676, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.5330412782885984, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3721876926755336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2927696623419467, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.36312997850944473, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.412020131980369, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3600328692603265, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.231001856460085, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.5310356923833988, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.20515882663591445, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5586516714172676, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.6814146225393374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3721876926755336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19711221093617493, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.766025707284018, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3837581277356663, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3600328692603265, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.231001856460085, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4067990539796542, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.20515882663591445, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7322401071347042, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.6814146225393374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3721876926755336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2927696623419467, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3068814510947402, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.297393738080634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3600328692603265, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.231001856460085, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.5764290553202827, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.20515882663591445, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5586516714172676, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.6814146225393374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3721876926755336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2927696623419467, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.766025707284018, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3837581277356663, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3600328692603265, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2355492743293883, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.5764290553202827, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.20515882663591445, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06164663361804401, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.3289110755849942, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.19613484664561015, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1042272751755042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5985826321970413, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.108738769724927, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09922652145032623, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.231001856460085, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.5764290553202827, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.20515882663591445, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1078496827858932, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.6814146225393374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3721876926755336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2927696623419467, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.766025707284018, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.1567662114785437, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2267070189063332, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.231001856460085, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.5764290553202827, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5140045436611886, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3514932220855713, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 2.168675265309883, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3721876926755336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.226585044905951, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.766025707284018, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3837581277356663, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20418892946520886, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.231001856460085, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.5764290553202827, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.20515882663591445, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5586516714172676, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.6814146225393374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3721876926755336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2927696623419467, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.766025707284018, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.34246831942429035, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09670483312302292, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.376477809264763, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.5764290553202827, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.14480226134304636, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5702372881656328, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.8100172833322163, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5754961311611427, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7663119492587643, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.766025707284018, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3837581277356663, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.17909339815214184, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.231001856460085, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.5764290553202827, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.026425607793659, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5586516714172676, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.901110334561386, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3721876926755336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.41899773237896143, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4938675909780135, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.7546822141555523, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3600328692603265, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2706643261718706, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.8046234854523524, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9353991107455935, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5586516714172676, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.6814146225393374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3721876926755336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2927696623419467, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.766025707284018, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3837581277356663, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3600328692603265, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.231001856460085, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.5764290553202827, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.20515882663591445, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0462790336569605, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.6814146225393374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5086579162400536, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7443087500316521, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4033845321179712, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.7520389771173392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3719402405765901, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.26768284165196315, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.39990792898470495, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6770862642722935, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3536993550108822, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.9767440061169672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07338226426079764, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.802393976336845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16225679006974006, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.7520389771173392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8316251390124831, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2001163557449528, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4855360698182798, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6835719711390859, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.698953119013138, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.9767440061169672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07991246350226089, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.802393976336845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16225679006974006, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.7520389771173392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4730946229106866, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2845171205095904, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4855360698182798, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6770862642722935, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3536993550108822, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.9767440061169672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07338226426079764, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.802393976336845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16225679006974006, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.7520389771173392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9998724529391532, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.26768284165196315, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4855360698182798, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6770862642722935, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3536993550108822, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.9767440061169672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07338226426079764, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.802393976336845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16225679006974006, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.7520389771173392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3719402405765901, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.26768284165196315, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4855360698182798, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6770862642722935, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.162388959049762, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.8764739568872115, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07338226426079764, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.802393976336845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16225679006974006, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.026165474940668, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3719402405765901, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.26768284165196315, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.358612652841212, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6770862642722935, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3536993550108822, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.9767440061169672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07338226426079764, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.802393976336845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16225679006974006, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.7520389771173392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.07643266550764216, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.26768284165196315, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4855360698182798, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6770862642722935, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3536993550108822, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.9767440061169672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07338226426079764, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.802393976336845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16225679006974006, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.7520389771173392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3719402405765901, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2946177622404073, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8980660347614389, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6770862642722935, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3536993550108822, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.07719106573012402, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07338226426079764, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.802393976336845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16225679006974006, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.7520389771173392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4570429276541454, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0123278163308007, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4855360698182798, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.024563679608776368, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3536993550108822, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.9767440061169672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07338226426079764, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.842003331867234, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16225679006974006, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.2435731718973955, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3719402405765901, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.39263493479570477, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.12616676208797506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6770862642722935, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3536993550108822, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.9767440061169672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07338226426079764, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.802393976336845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4018301106723208, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.7520389771173392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9343344965596072, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.26768284165196315, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4855360698182798, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6770862642722935, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.025688842793372357, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.9767440061169672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07338226426079764, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.802393976336845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.12221646068735006, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.7520389771173392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3719402405765901, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.26768284165196315, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4855360698182798, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6770862642722935, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3536993550108822, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.9767440061169672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07338226426079764, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.802393976336845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16225679006974006, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.993831860456447, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.746550731602063, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.26768284165196315, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4855360698182798, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6770862642722935, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9265618576305394, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.9767440061169672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5880252937180567, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.335994151493778, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16225679006974006, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.4839599132759127, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6466567712685356, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.26768284165196315, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4855360698182798, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6770862642722935, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3536993550108822, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.9767440061169672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07338226426079764, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.802393976336845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16225679006974006, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.7520389771173392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9930093553693284, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.26768284165196315, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4855360698182798, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6770862642722935, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3536993550108822, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.9767440061169672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5054492783296142, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9398092568083112, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16225679006974006, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.7520389771173392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0893045338643814, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.29399267928391565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4855360698182798, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8470987660146161, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3536993550108822, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.9767440061169672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3977636101958069, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6372677585020063, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16225679006974006, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.7520389771173392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3339490904647777, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.26768284165196315, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4855360698182798, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6770862642722935, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3536993550108822, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.9767440061169672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07338226426079764, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.802393976336845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.05054410200328449, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.7520389771173392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3719402405765901, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.26768284165196315, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4855360698182798, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6770862642722935, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.796675568993263, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.3143798508378052, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.33244740036774667, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.802393976336845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16225679006974006, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.7520389771173392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3719402405765901, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.26768284165196315, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4855360698182798, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9492117587207587, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5329179478380008, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.9767440061169672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07338226426079764, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.802393976336845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16225679006974006, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.7520389771173392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9409684824944031, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.26768284165196315, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6162705262585241, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6770862642722935, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3536993550108822, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.9767440061169672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07338226426079764, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.3329044062199067, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16225679006974006, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.895694597097411, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.699293149376136, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.26768284165196315, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4855360698182798, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9987091407555146, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0492962211066004, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.9767440061169672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07338226426079764, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.802393976336845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16225679006974006, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.7520389771173392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3719402405765901, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.26768284165196315, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3437204862565097, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6770862642722935, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3536993550108822, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.9767440061169672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07338226426079764, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.802393976336845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16225679006974006, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.7520389771173392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3719402405765901, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.26768284165196315, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4855360698182798, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6770862642722935, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3536993550108822, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.9767440061169672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5364581057357971, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.802393976336845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16225679006974006, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.7520389771173392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3719402405765901, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.26768284165196315, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3321634604355581, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6770862642722935, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3536993550108822, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.9767440061169672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07338226426079764, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.071339263249734, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16225679006974006, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.893747486283843, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0741332693605705, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.26768284165196315, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4855360698182798, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6770862642722935, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3536993550108822, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.9767440061169672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07338226426079764, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.802393976336845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16225679006974006, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.7520389771173392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.398492535867601, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.26768284165196315, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4855360698182798, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6770862642722935, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4529704904205628, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.9767440061169672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3904257785607569, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3756254909786867, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16225679006974006, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.7520389771173392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3719402405765901, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.26768284165196315, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4855360698182798, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6770862642722935, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3536993550108822, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.9767440061169672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07338226426079764, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.802393976336845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16225679006974006, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.448426486816861, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3719402405765901, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.26768284165196315, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4855360698182798, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6770862642722935, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3536993550108822, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.9767440061169672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07338226426079764, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2145767083292895, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16225679006974006, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.7520389771173392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3719402405765901, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7624280014019149, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4855360698182798, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6770862642722935, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3536993550108822, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.8759754374191969, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3934214888028428, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.802393976336845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16225679006974006, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.076606134628001, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2684596606395435, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.31217066280175, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6479284642407059, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6770862642722935, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3536993550108822, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.9767440061169672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07338226426079764, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.802393976336845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0730856267522444, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.7520389771173392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3719402405765901, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.26768284165196315, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4855360698182798, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6770862642722935, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3536993550108822, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.6330510771185893, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02891181763853093, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.802393976336845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16225679006974006, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.7520389771173392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3719402405765901, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.26768284165196315, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4855360698182798, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6647048534533885, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3536993550108822, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.9767440061169672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07338226426079764, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.802393976336845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16225679006974006, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.7520389771173392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3719402405765901, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.26768284165196315, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4855360698182798, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3392722954322647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3536993550108822, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.9767440061169672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07338226426079764, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.802393976336845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16225679006974006, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.7520389771173392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3719402405765901, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.26768284165196315, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6192599237804559, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6770862642722935, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3536993550108822, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.9767440061169672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16239809026668484, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.802393976336845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16225679006974006, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.7520389771173392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3719402405765901, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.26768284165196315, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1368396515417814, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6770862642722935, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3536993550108822, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.9767440061169672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07338226426079764, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.4420443797221782, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16225679006974006, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.8765577625618923, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3719402405765901, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2534742032365029, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4855360698182798, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6770862642722935, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3536993550108822, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.9767440061169672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.26489240095927014, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.802393976336845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16225679006974006, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.7520389771173392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3719402405765901, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.26768284165196315, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4855360698182798, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6770862642722935, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1367054166845203, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.9767440061169672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07338226426079764, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.802393976336845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7416870832908831, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.7520389771173392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0200543420786492, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.26768284165196315, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5331223697987405, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6770862642722935, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3536993550108822, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.9767440061169672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07338226426079764, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.802393976336845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16225679006974006, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.7520389771173392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1792188162366055, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.26768284165196315, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4855360698182798, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0237408101422385, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3536993550108822, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.4749916757183471, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.16793125326777283, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.802393976336845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16225679006974006, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.7520389771173392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3719402405765901, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.26768284165196315, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4855360698182798, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6770862642722935, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3536993550108822, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.9767440061169672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9391764965323117, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.802393976336845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.26083395249221436, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.7520389771173392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3719402405765901, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.26768284165196315, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4855360698182798, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6770862642722935, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3536993550108822, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 1.3567575704664063, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.14866218704118794, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.802393976336845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16225679006974006, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.3692930010157047, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3719402405765901, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.26768284165196315, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4855360698182798, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6770862642722935, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3536993550108822, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.9767440061169672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.05603163820266645, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.32884080381055103, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16225679006974006, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.7520389771173392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3719402405765901, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.26768284165196315, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4855360698182798, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5111294015234761, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3536993550108822, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.9767440061169672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07338226426079764, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.802393976336845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16225679006974006, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.7520389771173392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0608683518806952, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.26768284165196315, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4855360698182798, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6770862642722935, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3536993550108822, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.9715609221796879, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07338226426079764, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.322524818296265, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16225679006974006, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.7520389771173392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3719402405765901, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.26768284165196315, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4855360698182798, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.13737236209299974, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3536993550108822, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.9180731923767731, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07338226426079764, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.802393976336845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16225679006974006, enabled: true}
species:
  - id: 0
    best_fitness: 1.6898265817498626
    last_improved: 2
    created: 0
    members: [10000, 10001, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10041, 10042, 10043, 10045, 10046, 10048, 10050, 10051, 10055, 10056, 10057, 10060, 10061, 10062, 10064, 10065, 10066, 10067, 10068, 10071, 10072, 10074, 10075, 10076, 10077, 10078, 10079, 10081, 10082, 10085, 10086, 10087, 10088, 10089, 10090, 10092, 10093, 10094, 10095, 10097, 10098, 10099]
    representative:
      id: 9913
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.57541804023195, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.5212750691389794, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.26768284165196315, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 3.7532411696558823, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.034347179419147514, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.4523053157032115, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.4830208462823325, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.2820921044306697, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.6165361544502737, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.7378545578133429, enabled: true}
  - id: 42
    best_fitness: 1.6898265817498626
    last_improved: 97
    created: 96
    members: [10002, 10040, 10044, 10047, 10049, 10052, 10053, 10054, 10058, 10059, 10063, 10069, 10070, 10073, 10080, 10083, 10084, 10091, 10096]
    representative:
      id: 9933
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.1543092477222363, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.5212750691389794, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.36897132413182493, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.8579758523416223, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.8769508960080963, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.19997306803042403, enabled: false}
        - {innovation: 6, source: 1, target: 6, weight: 0.13739362119253543, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.07338226426079764, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.9828314761968933, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.2784538325833439, enabled: true}
champion:
  fitness: 1.6898265817498626
  generation: 2
  genome:
    id: 250
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7972647840121163, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.441635105772336, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8336661024753174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4339369571181748, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0833146218558671, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7282283509242768, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9359134880622704, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8006993294895175, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9558245226593578, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3716857393043309, enabled: true}
history:
  - [0, 2.558797384949664e-94, 2.5587973849496636e-96, 2.5459712521261805e-95, 0, 39, 1, 6, 10, 0]
  - [1, 0.7060255450503333, 0.05722493400151616, 0.16539530909722897, 0, 178, 1, 6, 10, 0]
  - [2, 1.6898265817498626, 0.19536907543537993, 0.3095723454560993, 0, 250, 1, 6, 10, 0]
  - [3, 1.6898265817498626, 0.3408974827209501, 0.41403922177224434, 0, 300, 1, 6, 10, 0]
  - [4, 1.6898265817498626, 0.4113974447061017, 0.4228649925139576, 0, 400, 1, 6, 10, 0]
  - [5, 1.6898265817498626, 0.47757243260120624, 0.41599235600121437, 0, 500, 1, 6, 10, 0]
  - [6, 1.6898265817498626, 0.4830449468628317, 0.451324047507503, 0, 600, 1, 6, 10, 0]
  - [7, 1.6898265817498626, 0.419673182685278, 0.4385395389352353, 0, 700, 1, 6, 10, 0]
  - [8, 1.6898265817498626, 0.4887517002235694, 0.49703521243465165, 0, 800, 1, 6, 10, 0]
  - [9, 1.6898265817498626, 0.6268133963850048, 0.5567578462956002, 0, 900, 1, 6, 10, 0]
  - [10, 1.6898265817498626, 0.6851859418061881, 0.5353056359508493, 0, 1000, 1, 6, 10, 0]
  - [11, 1.6898265817498626, 0.6289088623987227, 0.5667900712006285, 0, 1100, 1, 6, 10, 0]
  - [12, 1.6898265817498626, 0.6884068796981201, 0.6517364045991445, 0, 1200, 1, 6, 10, 0]
  - [13, 1.6898265817498626, 0.6041317740856602, 0.6110571625855201, 0, 1300, 2, 6, 10, 0]
  - [14, 1.6898265817498626, 0.7456634277983258, 0.6398315536513889, 0, 1400, 2, 6, 10, 0]
  - [15, 1.6898265817498626, 0.7367068676995677, 0.5742622074892723, 0, 1500, 1, 6, 10, 0]
  - [16, 1.6898265817498626, 0.6523635240379445, 0.6042704549468557, 0, 1600, 1, 6, 10, 0]
  - [17, 1.6898265817498626, 0.7087956398965278, 0.5856479755915335, 0, 1700, 1, 6, 10, 0]
  - [18, 1.6898265817498626, 0.6490209659862181, 0.6112528526584539, 0, 1800, 1, 6, 10, 0]
  - [19, 1.6898265817498626, 0.7355709612684183, 0.6152607029129871, 0, 1900, 1, 6, 10, 0]
  - [20, 1.6898265817498626, 0.8326695072566824, 0.6856544684210326, 0, 2000, 1, 6, 10, 0]
  - [21, 1.6898265817498626, 0.7824886365294421, 0.6678040153706462, 0, 2100, 2, 6, 10, 0]
  - [22, 1.6898265817498626, 0.6946286469379273, 0.5915479367662428, 0, 2200, 1, 6, 10, 0]
  - [23, 1.6898265817498626, 0.8578748498040808, 0.6331125328310466, 0, 2300, 2, 6, 10, 0]
  - [24, 1.6898265817498626, 0.7217871465041498, 0.5608064041149631, 0, 2400, 2, 6, 10, 0]
  - [25, 1.6898265817498626, 0.7001508864402907, 0.5125527834633532, 0, 2500, 3, 6, 10, 0]
  - [26, 1.6898265817498626, 0.7020066470781104, 0.5938556465782806, 0, 2600, 1, 6, 10.01, 0.01]
  - [27, 1.6898265817498626, 0.7258774337085225, 0.5655207165251522, 0, 2700, 2, 6, 10, 0]
  - [28, 1.6898265817498626, 0.9009121254196205, 0.6939178702697122, 0, 2800, 2, 6, 10, 0]
  - [29, 1.6898265817498626, 0.7241711351139366, 0.663362438944551, 0, 2900, 2, 6, 10, 0]
  - [30, 1.6898265817498626, 0.8979772967906205, 0.6960777206012951, 0, 3000, 2, 6, 10.01, 0.01]
  - [31, 1.6898265817498626, 0.761994012186124, 0.6791842439444691, 0, 3100, 1, 6, 10, 0]
  - [32, 1.6898265817498626, 0.6659231290779266, 0.6786456217151943, 0, 3200, 1, 6, 10, 0]
  - [33, 1.6898265817498626, 0.8859214567405475, 0.6716346021351314, 0, 3300, 2, 6, 10, 0]
  - [34, 1.6898265817498626, 0.7554341144093919, 0.6165610780676055, 0, 3400, 2, 6, 10.01, 0.01]
  - [35, 1.6898265817498626, 0.7507604355762263, 0.6049559111041826, 0, 3500, 3, 6, 9.99, 0]
  - [36, 1.6898265817498626, 0.8041684513474051, 0.6305367588860364, 0, 3600, 2, 6, 9.96, 0]
  - [37, 1.6898265817498626, 0.7536983189329937, 0.6252678208683586, 0, 3700, 3, 6, 9.88, 0]
  - [38, 1.6898265817498626, 0.5258663789321498, 0.5543264582026867, 0, 3800, 3, 6, 9.84, 0.01]
  - [39, 1.6898265817498626, 0.7958400268610668, 0.6622972281594041, 0, 3900, 4, 6, 9.9, 0.05]
  - [40, 1.6898265817498626, 0.9853258450683217, 0.6502272859252809, 0, 4000, 2, 6, 9.47, 0]
  - [41, 1.6898265817498626, 0.9246890174757064, 0.6565764013526624, 0, 4100, 3, 6, 9.48, 0]
  - [42, 1.6898265817498626, 0.9724660413190719, 0.7007314570403139, 0, 4200, 3, 6, 9.36, 0.01]
  - [43, 1.6898265817498626, 0.8014670883531952, 0.636125868479057, 0, 4300, 3, 6, 9.5, 0]
  - [44, 1.6898265817498626, 0.6856407724863972, 0.6270281170995021, 0, 4400, 3, 6, 9.44, 0]
  - [45, 1.6898265817498626, 0.7329683765183662, 0.6316578656015466, 0, 4500, 3, 6, 9.56, 0]
  - [46, 1.6898265817498626, 0.8174402240241523, 0.669152240995174, 0, 4600, 3, 6, 9.41, 0]
  - [47, 1.6898265817498626, 0.9383511588137915, 0.6802150007892993, 0, 4700, 3, 6, 9.41, 0]
  - [48, 1.6898265817498626, 0.926888273813045, 0.6982646420127465, 0, 4800, 2, 6, 9.18, 0]
  - [49, 1.6898265817498626, 0.8791333167796597, 0.710997688817534, 0, 4900, 2, 6, 9.25, 0.01]
  - [50, 1.6898265817498626, 0.8921003856468639, 0.7151016669769861, 0, 5000, 2, 6, 9.15, 0]
  - [51, 1.6898265817498626, 0.6526697440755739, 0.6593703849449218, 0, 5100, 3, 6, 9.16, 0]
  - [52, 1.6898265817498626, 0.7099554374156648, 0.5898556464227565, 0, 5200, 4, 6, 9.12, 0]
  - [53, 1.6898265817498626, 0.9836076204740539, 0.6740627457364368, 0, 5300, 3, 6, 9.35, 0]
  - [54, 1.6898265817498626, 0.7000638108347892, 0.6558602316530742, 0, 5400, 3, 6, 9.24, 0.01]
  - [55, 1.6898265817498626, 0.7722225883964464, 0.6438413079636328, 0, 5500, 3, 6, 9.3, 0]
  - [56, 1.6898265817498626, 0.6036565420514008, 0.6984741622025262, 0, 5600, 3, 6, 9.15, 0]
  - [57, 1.6898265817498626, 0.7246680242767437, 0.687862567199453, 0, 5700, 3, 6, 9.19, 0]
  - [58, 1.6898265817498626, 0.7887490307002045, 0.6331496516306737, 0, 5800, 3, 6, 9.18, 0.01]
  - [59, 1.6898265817498626, 0.6994880560433521, 0.6695309648126369, 0, 5900, 3, 6, 9.21, 0]
  - [60, 1.6898265817498626, 0.8972063447419797, 0.6389894868310266, 0, 6000, 4, 6, 9.31, 0]
  - [61, 1.6898265817498626, 0.7324486205917431, 0.6582654371354449, 0, 6100, 2, 6, 9.22, 0]
  - [62, 1.6898265817498626, 0.7735160753849868, 0.6869445890364313, 0, 6200, 3, 6, 9.32, 0]
  - [63, 1.6898265817498626, 0.9191497854148649, 0.6399120869806857, 0, 6300, 4, 6, 9.23, 0]
  - [64, 1.6898265817498626, 0.8435368581261031, 0.6495011288312733, 0, 6400, 4, 6, 9.3, 0]
  - [65, 1.6898265817498626, 0.8437016566654059, 0.6350187151852457, 0, 6500, 3, 6, 9.17, 0]
  - [66, 1.6898265817498626, 0.8410825569433343, 0.6007227166866776, 0, 6600, 3, 6, 9.64, 0]
  - [67, 1.6898265817498626, 0.9138722504487616, 0.6319009416721841, 0, 6700, 3, 6, 9.6, 0]
  - [68, 1.6898265817498626, 0.7974407076104529, 0.6702560639251387, 0, 6800, 2, 6, 9.32, 0]
  - [69, 1.6898265817498626, 0.7433908560653509, 0.6788180228848976, 0, 6900, 4, 6, 9.39, 0.01]
  - [70, 1.6898265817498626, 0.7003376955115269, 0.6333835446720514, 0, 7000, 3, 6, 9.6, 0]
  - [71, 1.6898265817498626, 0.6766685840774808, 0.6126887215441031, 0, 7100, 3, 6, 9.51, 0]
  - [72, 1.6898265817498626, 0.7901619121789817, 0.6435248242102464, 0, 7200, 4, 6, 9.44, 0]
  - [73, 1.6898265817498626, 0.7039984629095415, 0.6461482029950418, 0, 7300, 5, 6, 9.63, 0]
  - [74, 1.6898265817498626, 0.7909111210502179, 0.5986016935941066, 0, 7400, 3, 6, 9.24, 0]
  - [75, 1.6898265817498626, 0.8303574411319425, 0.6347306396751291, 0, 7500, 4, 6, 9.3, 0]
  - [76, 1.6898265817498626, 0.8419283146675509, 0.6500400657054022, 0, 7600, 4, 6, 9.5, 0]
  - [77, 1.6898265817498626, 0.7161221887156217, 0.6040192697829118, 0, 7700, 3, 6, 9.53, 0]
  - [78, 1.6898265817498626, 0.6908699189583519, 0.6332716686690599, 0, 7800, 4, 6, 9.5, 0]
  - [79, 1.6898265817498626, 0.783261661540861, 0.6398444143153829, 0, 7900, 4, 6, 9.46, 0]
  - [80, 1.6898265817498626, 0.7303417197622377, 0.6277629139441638, 0, 8000, 6, 6, 9.32, 0]
  - [81, 1.6898265817498626, 0.6080008559099747, 0.5873901950463128, 0, 8100, 2, 6, 9.22, 0]
  - [82, 1.6898265817498626, 0.6726037184557176, 0.6662380804508047, 0, 8200, 4, 6, 9.29, 0]
  - [83, 1.6898265817498626, 0.8012134553771268, 0.671138956815619, 0, 8300, 2, 6, 9.29, 0]
  - [84, 1.6898265817498626, 0.6343196176470101, 0.614853725954865, 0, 8400, 4, 6, 9.27, 0]
  - [85, 1.6898265817498626, 0.617231896521441, 0.6643618487043645, 0, 8500, 4, 6, 9.49, 0]
  - [86, 1.6898265817498626, 0.6862275575819262, 0.6535679055384155, 0, 8600, 4, 6, 9.76, 0]
  - [87, 1.6898265817498626, 0.8385507561550619, 0.5914361807807303, 0, 8700, 2, 6, 9.84, 0]
  - [88, 1.6898265817498626, 0.8584616387880741, 0.6988616018396733, 0, 8800, 3, 6, 9.4, 0]
  - [89, 1.6898265817498626, 0.8669075203281639, 0.7390970288655886, 0, 8900, 2, 6, 9.69, 0]
  - [90, 1.6898265817498626, 0.807962552006162, 0.6795909757939185, 0, 9000, 3, 6, 9.39, 0]
  - [91, 1.6898265817498626, 0.9049785687478519, 0.7081821962816451, 0, 9100, 3, 6, 9.35, 0]
  - [92, 1.6898265817498626, 0.969466038389111, 0.7168672405525305, 0, 9200, 2, 6, 9.37, 0]
  - [93, 1.6898265817498626, 0.8405748371780308, 0.6655475471078185, 0, 9300, 3, 6, 9.34, 0]
  - [94, 1.6898265817498626, 0.729582078780996, 0.657893936941447, 0, 9400, 4, 6, 9.57, 0]
  - [95, 1.6898265817498626, 0.8359847309979918, 0.5719831758198463, 0, 9500, 3, 6, 9.14, 0]
  - [96, 1.6898265817498626, 0.7699961524536105, 0.6537087679030749, 0, 9600, 2, 6, 9.08, 0]
  - [97, 1.6898265817498626, 0.8652028554675857, 0.6771425448475842, 0, 9700, 2, 6, 9.12, 0]
  - [98, 1.6898265817498626, 0.7689297003203254, 0.6697504629704893, 0, 9800, 3, 6, 9.2, 0]
  - [99, 1.6898265817498626, 0.6456531155635297, 0.6638590042919861, 0, 9900, 4, 6, 9.22, 0]
# checksum 35c24d4b2fd6c54b
