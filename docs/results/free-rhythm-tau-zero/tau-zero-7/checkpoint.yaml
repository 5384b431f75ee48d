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

rng: 4370904265635232369 935311953482661144 576674937183346382 2746232475459157567 10703055819483528557 922437852268677515 17206473400029782201 13841798549122498840 17880053236115935322 2108013668657280540 16276712868177668108 14581651909211924872 3674279876784979361 9693819318306162331 9541261986431586262 13465012502687443483 17068871420582758497 8697119980908782772 654854564271221267 14137972637659665594 396182279090801198 15256105181141126952 16163683964059512007 14823460302284425646 13658398321596317644 17141355295545412637 4263817514549419716 12602844405334901789 11152760641029060049 9952005467969592604 2839186864856391480 17844007241193368637 12507710380030836550 9418520327824818378 12642842693664163760 9484156749780501035 7236349614120257921 8679762168920936869 13712950079995664666 9725378644743578917 1872502382161156573 11386312551816528096 9192275630802154193 5966226959558282235 18149139271252292148 13603485794247281615 11303174815078804276 1567458349761254668 14853289956257346079 1184726472059419109 13234556188302414385 6037661784693976836 5531432500939297574 5393772913648735023 7639641231624370456 3433661979774668646 18211141934560347515 3365795856451043482 4373221931987692098 2641466669788518015 2673003414996540221 17729613425187417380 11546189328363448268 467959189452861806 14870715574419012295 10299924075854956758 17985292015845482676 8497310450985796875 4824905677183515755 7783701489206379178 9269664910731336225 3284927145983391317 6827930245028712818 9331148173370396518 1822359915110527503 11320860978741134732 2613121541541787413 4711734622159737660 7688068306553225221 294125355936624534 16286340243482958840 14768527157676980384 8464313312355054483 5169123554421604648 2397226318341667 8753807598709772943 13367464333241508130 10647623944839540450 8759908501609822979 15367026531329531575 13951001456717539543 6742610273489355765 14621270920034994913 1403792969101963523 3390381469106392317 11653617142782959824 2910686468948916115 16585587160247225707 13126301282843588791 339329388154269212 14815309005136065412 1513009502491280214 15527478616730403515 8628314923695684511 2772210620812373820 7550987212653774053 5211860596665426103 5608019825700853630 2387976187032783579 466438376123713513 8545261998514235783 17313475927453433564 11774383247865076459 14898846429349321107 2214450596272582626 9053687994586127452 9566276214063063058 14259193861537308951 7102086692685859103 15251402889253454726 14095192201436428240 567004243475247005 4768156941912876185 1699515637823543167 9116569072667931647 2487750534775673918 5524581895790078829 10353366565128206784 17026117524845631157 5381614233516197557 12798908820408230533 14118803738662364549 8559052883920402076 7269162800863796252 16194515225284916856 1057741259656608888 17164858160889128657 9539976524160099644 11666154547983513496 10334320674379911317 6082756939233241900 10836150621338682643 11503793054892101780 18013107442733052089 76916415043838746 6441257047557747486 2550657749210126452 11342240539030883400 17771512839880492374 7237903853374730204 16960716717439164188 13637290854771206271 9175744326039298401 9038205170590613124 17642870556318645873 13009943623393635910 14929058061639187476 1539963468056768673 3371083061529210499 17192918284932727206 4815287996007186709 14843165197274395257 17370970997717350039 11439017463872862299 8645662458530976374 7913652831741252554 344653307293848033 9414238108857277124 786708255032672210 13755929683058468598 12099559691233804329 8629413970803488791 10920591584863710506 5514562643110223209 12756475638503195881 1788228750518494364 5224526495082702796 12580823097119760543 16071578154768339629 9042870245293682253 2220351244759873979 7292859598067861554 15402859868542525429 18133621197988822277 8929562122920418116 800030138641363103 3878601224971774711 16514303135021684329 1007602107936792592 14363670361555334671 8941147670795763151 3561940369997153667 16615988429439404792 8050262307062164725 16240909734259159765 11204176894684304973 8331485894298606488 6822060686026081021 15146377602580377806 8564662556684793582 16573153984316386761 5773398488232058099 2368410653625007264 1450740025110066646 11397162076940498800 4916330207628258959 17161746437669062816 15130229438015181090 11417062128330030387 265109344206638641 9278862427694840257 844276085166391151 7087330773340696866 1412754713313689935 5745571535041495956 13556476303970340881 10312513439310195395 17721323694701268978 1758756661767196218 8885519453985987625 15552159439629576677 7865695493972182941 4298480759889330203 17516451709987864734 8958968486244303739 6383762483733667448 13704333513315540209 8165820428596769867 7199901717553635535 16052434443927949339 15028400985789137055 16496094233888566287 7240086177715006071 6048228382672819801 4384021731860758631 8770947534141268683 8348442911474016808 2852655653092893270 17154884975014020289 3609639851185279034 3681174814170612573 7494858568578946844 6128169418104406109 4805031956748830531 10053402630882933202 3336552291925569599 14036434144591574285 10887609120514760727 16479276924282655935 18243489413232053160 12675874123710303599 7653180356808384962 15951672021984954624 16742675560900185129 5484608139776752709 4746581469506156990 4843602232817690035 15265671113839984253 4270223518174362658 8089311351867215571 16718057861531510877 12546634130759141707 8952946500776529662 14531272498939124567 14619827184008692748 14041635410365190948 13444409659593720481 4223427659195710541 2042155611711873082 16877870480134588396 17713505829090210591 280039070300707134 8901194845736425679 14190457781986601667 9376954117139974747 5965984574764315189 4325957388425212623 13429796475123580633 11992278608520120677 2840050332784510657 16069932364989181886 8196840579990563898 3356614736733613166 11805005331473873161 18072692968987050160 1888995966902947624 5893447750239976157 14450402008823879046 9357961482540913242 16279825814006831971 5075680116033207606 17235312659299590399 837243859190014522 11135383026340340464 15556512472199062835 7868904475811446939 17936502551345005933 8381249652150671106 2426855033336432399 14636689716987210121 16828455593493535636 10092701362943166996 4587306416789929573 1492200493845512035 3326936397758266114 14424320180061598812 17733591386900557839 4088330860192862487 4558234666047406366 7165287888488351625 4070399995515917814 7945777031573981847 174
next_genome_id: 10100
next_species_id: 152
threshold: 6
innovations:
  next_node: 14
  next_innovation: 30
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 11, 24], [1, 12, 26], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 9, 20], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 10, 22], [3, 13, 28], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [9, 6, 21], [10, 7, 23], [11, 7, 25], [12, 5, 27], [13, 8, 29]]
  splits: [[1, 5, 12], [1, 7, 11], [2, 6, 9], [3, 7, 10], [3, 8, 13]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0761813232731363, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3885851890748597, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3480159445122729, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.686685477425946, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1857698170846094, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5773315090782762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2025224686792939, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.28897157981552635, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5843468936196787, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8356688705799393, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2436624596712217, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.42049232894682487, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.07788738098018722, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9974996553156348, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0264086329331772, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.830035159125931, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9115147815029359, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.031990691840343644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.12205008723126554, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.9463377038621474, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3422637644498754, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7095266938354197, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3480159445122729, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.686685477425946, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.895891583877755, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.625592488727336, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2025224686792939, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7333434814498496, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1475953193574, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8102656893398061, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4392389584385029, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7112030238378964, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.07788738098018722, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2362744113118183, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3810874733201237, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7619158802854997, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7279422951345164, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8170652806767476, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.12876904590171656, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.4219587866185344, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3422637644498754, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8583710952548822, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3480159445122729, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0378709087724722, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8368771749192658, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5773315090782762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2025224686792939, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17020312916316152, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5843468936196787, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8356688705799393, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2099751070428044, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.37871612895090323, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.16841439552542323, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3997510379874614, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0264086329331772, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7619158802854997, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4212941462448394, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5719983949221865, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.12876904590171656, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.575056382878393, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3422637644498754, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7095266938354197, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3480159445122729, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.686685477425946, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8117555747314955, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5773315090782762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2025224686792939, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7333434814498496, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5488681255405463, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8356688705799393, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6217614089343616, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.42049232894682487, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.07788738098018722, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4888339185129906, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0264086329331772, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8733668840517237, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7279422951345164, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.031990691840343644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0907354495716937, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.0643037564764968, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.547474423749166, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7579207233583831, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3480159445122729, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3012583789056551, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8117555747314955, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5773315090782762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2025224686792939, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.373240559423152, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5843468936196787, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8356688705799393, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4702133267653076, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.42049232894682487, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7219699186631297, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.435305030253888, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9733377558000869, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8733668840517237, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.258548072794573, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.031990691840343644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.12876904590171656, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.575056382878393, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3422637644498754, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.313293502480679, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8138329107326496, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0908654177749306, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0463863153592268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08009008934191453, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0969135830909214, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.28897157981552635, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8397496726264815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3475347607410719, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4392389584385029, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.15923705250377562, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.07788738098018722, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7498300297085327, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.811569317885562, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7619158802854997, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7147573977192161, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7061353752521453, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.0002236139194561615, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.4219587866185344, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3422637644498754, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7095266938354197, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2172688244626837, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9618390627184052, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8117555747314955, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5773315090782762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2025224686792939, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7333434814498496, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0882387717952255, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8356688705799393, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4392389584385029, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.42049232894682487, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.07788738098018722, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9974996553156348, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3881503788963339, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8733668840517237, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7279422951345164, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.00498013515455864, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.45134011957252407, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.935554782885118, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7099599459319443, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3885851890748597, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3480159445122729, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.686685477425946, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3981138733505387, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5773315090782762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2025224686792939, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7333434814498496, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5843468936196787, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5185141889394007, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4392389584385029, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.07148132453566053, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9187465344107945, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2362744113118183, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0264086329331772, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7619158802854997, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9115147815029359, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8170652806767476, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.12876904590171656, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.729212643402573, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2995099126139916, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6743438896318468, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5953012389166652, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.9020216855413166, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6026133986624804, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6882377581701993, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.550774056175078, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9426438054743096, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1498325858720198, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4940274186739397, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6864913355437289, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7533486662115232, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.049723065755509194, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6822272299141445, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4748702802296334, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.328784867415568, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4414526327610333, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.20615383824051658, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6049212317011907, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8245813466038641, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.924747035648687, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6743438896318468, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.656825573882309, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.9020216855413166, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6026133986624804, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6882377581701993, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.550774056175078, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9426438054743096, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1498325858720198, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.405789280572063, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6864913355437289, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7533486662115232, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.013877789186058767, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6822272299141445, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5476279140901747, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.328784867415568, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4414526327610333, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.20615383824051658, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6049212317011907, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8245813466038641, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2995099126139916, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6743438896318468, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5953012389166652, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.9020216855413166, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6026133986624804, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6882377581701993, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.550774056175078, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9426438054743096, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1498325858720198, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4940274186739397, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6864913355437289, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7533486662115232, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.049723065755509194, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6822272299141445, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4748702802296334, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.918997604116409, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1592723617615803, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.20615383824051658, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0276655152004444, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1911246323720228, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.22177542175715753, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.062319609129120046, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.16665466506621895, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.079930225029864, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6026133986624804, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8232920362417866, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.550774056175078, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.106485337194373, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2590007689364304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.8382268273382225, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6864913355437289, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.859499748366208, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.049723065755509194, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8342766403897397, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4748702802296334, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.328784867415568, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.019764305068428634, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.055142442330726, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.78921701935282, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8245813466038641, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.22177542175715753, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6743438896318468, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5953012389166652, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.9020216855413166, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2389935380064556, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8232920362417866, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.681455340914247, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9426438054743096, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4219382337391115, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.8382268273382225, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4913174939454218, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.151313422816493, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.049723065755509194, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5445099034397243, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4748702802296334, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7387063515794279, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.898909318613297, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.055142442330726, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.325248517319484, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8245813466038641, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.036691370599813644, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6141247809732477, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.16665466506621895, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.9020216855413166, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6026133986624804, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6882377581701993, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 6.402121356464227, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.106485337194373, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.00753212087824684, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.8382268273382225, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.394897431194376, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5913741322272782, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.73878631034261, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5445099034397243, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.34251320427237886, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.326484916526746, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.2463369362195533, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6823931227328349, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5343968899803403, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.46081422654571513, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6325031851520861, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6141247809732477, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.390714721853466, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.9020216855413166, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6026133986624804, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05478572148639149, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.343082747275364, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.106485337194373, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3818244113278415, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.64955990319805, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.18677823712895747, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5913741322272782, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.049723065755509194, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8769691445891963, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4748702802296334, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0690519646000678, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.898909318613297, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.055142442330726, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.013127187981056943, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8245813466038641, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.04135641043584065, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6743438896318468, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.44009973858920454, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.5518283303207596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6026133986624804, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6882377581701993, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.550774056175078, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9426438054743096, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1455004451711222, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4940274186739397, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6864913355437289, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7533486662115232, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.049723065755509194, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6822272299141445, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4748702802296334, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.328784867415568, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.426763901204776, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.20615383824051658, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6049212317011907, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8245813466038641, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.036691370599813644, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8358462920151535, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8301426186044013, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.3802447744875006, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2906209252058654, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6882377581701993, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.864725040201165, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9426438054743096, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1498325858720198, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4940274186739397, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7358520506675857, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5913741322272782, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.49865332575881893, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6822272299141445, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7838505469173993, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.328784867415568, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4414526327610333, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.44397184571472564, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.325248517319484, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8245813466038641, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8806751329881792, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7471421800657969, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6040007602512225, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11621918646343143, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0874963290962207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7142281583357758, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1788658576796307, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7591370942779543, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.017005562866893698, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1214489752743835, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.24850217276671283, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7323495197837155, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03036219691536768, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.42433922323183826, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.2109856548900484, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5760060238071623, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5606017389887312, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7500723394149706, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.03427721780363502, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.8412115255562425, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4772289399477907, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7471421800657969, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20113389266676346, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8429228216854032, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0874963290962207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6294476277154215, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4562588514897743, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7960288895675591, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.017005562866893698, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.647022764018659, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9022139853925857, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.48914430135456555, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03036219691536768, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.42433922323183826, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.0830774703063932, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6735262633316208, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7295895505196431, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7500723394149706, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3351435461052109, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.8412115255562425, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.09933887295856747, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7471421800657969, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20113389266676346, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.735842237123091, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7634076519815077, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8989180938132616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8805041735848089, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2737799400120273, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.017005562866893698, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1214489752743835, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.003597438570778211, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.48914430135456555, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03036219691536768, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.04258529641590425, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.4088161606283607, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.852879022916575, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2985817667267827, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7500723394149706, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5288676097412628, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.8412115255562425, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8806751329881792, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7471421800657969, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6040007602512225, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11621918646343143, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0874963290962207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7142281583357758, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1788658576796307, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.703986970881045, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.017005562866893698, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1214489752743835, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.24850217276671283, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7323495197837155, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03036219691536768, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.42433922323183826, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.3854888417069464, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5760060238071623, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.39858899700996064, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7500723394149706, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.03427721780363502, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.40690911077275027, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11349062397913481, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7471421800657969, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9375247878601523, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8429228216854032, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.06297619564755697, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5854697434589624, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8586958352682963, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.824811021082165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5342157141303421, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1214489752743835, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.18169770229280036, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.48914430135456555, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.13936106311679378, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.10573208695002412, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.0830774703063932, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5760060238071623, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7371709543227988, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8447246520939858, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4191091951216588, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.3465663595178303, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8806751329881792, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0076356782490132336, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6040007602512225, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.028307041235971997, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0874963290962207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7142281583357758, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4554501787168923, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7591370942779543, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.017005562866893698, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1214489752743835, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.18169770229280036, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4966270893021674, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2728983675544385, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.17445227906038874, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.0830774703063932, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5760060238071623, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5606017389887312, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8447246520939858, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1473865095467779, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.8412115255562425, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.09933887295856747, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7471421800657969, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2369616918506932, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.270168116388118, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0874963290962207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7142281583357758, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3039066966403907, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7591370942779543, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.017005562866893698, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1214489752743835, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.18169770229280036, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.48914430135456555, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03036219691536768, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.17445227906038874, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7768148330998115, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5760060238071623, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.862415087602219, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1337159543538777, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5677790048074082, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.218518776886895, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.09933887295856747, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1970657984928077, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.23679645207316302, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11621918646343143, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9788611615742259, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7142281583357758, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4554501787168923, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7591370942779543, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3575347243671641, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1214489752743835, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.18169770229280036, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7323495197837155, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03036219691536768, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.17445227906038874, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.2109856548900484, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.03633539460172852, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5606017389887312, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7500723394149706, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.03427721780363502, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.8412115255562425, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.09933887295856747, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.0667214446653025, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.746612678613006, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8087095490432188, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4524049001743786, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0024833109547056, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4554501787168923, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2737799400120273, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.017005562866893698, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1214489752743835, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.18169770229280036, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.305349044217327, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.22981265399155143, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5929322273428786, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.0830774703063932, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5760060238071623, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7295895505196431, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8447246520939858, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5288676097412628, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.8412115255562425, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16795908613680033, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.14699909817803292, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4191734475229054, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14376628861201074, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19397879535698404, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1771063409450635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2729102681518605, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.315909360027689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.19744745055234, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9626651326734521, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.21289749844595324, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.886281296497113, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.0168158360666255, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7615277586969265, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.831162091344246, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2245735291345585, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.888707197918802, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.21804461205228576, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5910486581508163, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9699218422383113, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.47626406301278634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9215987857371093, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4191734475229054, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2044355780047813, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19397879535698404, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1771063409450635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.616536971915163, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.315909360027689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.813390737764192, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9626651326734521, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.21289749844595324, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.886281296497113, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.0168158360666255, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3774053873877409, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5396286342323637, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.122672492160019, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.2591174555153852, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7550410821851578, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9662091754303547, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9699218422383113, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6851871770985991, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.14699909817803292, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5849231401522441, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3011477157521469, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19397879535698404, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1771063409450635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6627269187888343, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.315909360027689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2161918526002555, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.168813317478629, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.21289749844595324, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.769782302141415, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.1149908979263974, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5502048253999903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.831162091344246, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3709353516956393, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.935699183055489, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.21804461205228576, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5910486581508163, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7840864432398138, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16795908613680033, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.14699909817803292, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8621917684086355, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.049445511755211585, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.06550729550357653, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1771063409450635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2729102681518605, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.315909360027689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2939826078089003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9626651326734521, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9352260293970962, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.2574620916630215, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.0168158360666255, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7615277586969265, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.097765778200833, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2245735291345585, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.888707197918802, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.21804461205228576, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5910486581508163, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9699218422383113, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.47626406301278634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3225455387803762, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5823724236595713, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3527809988773911, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19397879535698404, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1953299038800067, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.616536971915163, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.315909360027689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.813390737764192, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7747744880708758, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9006838907501931, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5988608742246615, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.0168158360666255, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6414318786826667, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6089385876383218, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2245735291345585, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.888707197918802, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2884400318534927, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4222882147575596, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9699218422383113, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16795908613680033, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.14699909817803292, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4191734475229054, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14376628861201074, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8056626757741837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2439126591329277, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2495478815323386, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.315909360027689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.6617635515170517, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4490213104045533, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.21289749844595324, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.886281296497113, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7340532307507845, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7615277586969265, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4853344077868105, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2245735291345585, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7917109300230796, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.21804461205228576, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5910486581508163, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9699218422383113, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16795908613680033, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.14699909817803292, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5849231401522441, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14376628861201074, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0888755061375597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0395342318408076, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2729102681518605, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.315909360027689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.19744745055234, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9626651326734521, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.21289749844595324, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.886281296497113, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.510087590512503, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7615277586969265, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.831162091344246, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2245735291345585, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.935699183055489, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4106928127363845, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5910486581508163, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9699218422383113, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.47626406301278634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3225455387803762, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4191734475229054, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2044355780047813, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19397879535698404, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1771063409450635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.616536971915163, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.18081672307818708, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.813390737764192, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7747744880708758, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4547309542595812, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.19321791972946856, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.0168158360666255, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.44663296214688897, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6089385876383218, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2245735291345585, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.003325197228243, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.21804461205228576, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0472083872584474, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9699218422383113, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3034622134370045, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3225455387803762, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5849231401522441, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2044355780047813, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19397879535698404, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0395342318408076, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.616536971915163, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.315909360027689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.19744745055234, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.168813317478629, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.21289749844595324, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.886281296497113, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.0168158360666255, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5502048253999903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6089385876383218, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3709353516956393, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.420198894952205, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.21804461205228576, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3020466541914462, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7143815761108394, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16795908613680033, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.14699909817803292, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.28635364433969623, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.32361096430355685, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7978309005963683, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1771063409450635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7605668778390927, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.315909360027689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.3468134690171447, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8099475466871745, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1732702498391052, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.534544517402681, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.0168158360666255, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1803396012293628, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.831162091344246, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3297006880144019, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.209260427191988, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07662401192617332, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5910486581508163, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9699218422383113, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7689547054402428, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.07346494354291966, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8741740553126433, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.6738280968731347, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.403687711172472, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3514308289449719, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5750706193852257, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5559457067190504, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9813501769614541, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9334882836818772, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19696227488413787, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.698545779484342, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28119921746127524, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.0799452478785123, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.660372129259885, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.3038463393040267, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.6665461911586235, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0289384468000795, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.40497394607747117, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.8382786003200122, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7689547054402428, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.07346494354291966, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.32110128551336414, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.6738280968731347, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.403687711172472, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3514308289449719, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5750706193852257, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5559457067190504, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9813501769614541, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9334882836818772, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19696227488413787, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.698545779484342, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28119921746127524, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.47006140524682083, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.660372129259885, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.3038463393040267, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.99445532396412, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0289384468000795, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.40497394607747117, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.8382786003200122, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.09173412564993441, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.47272292344466227, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.22444079470538691, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.5670775139452746, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47470917116855477, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3514308289449719, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2183025324435954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2832408399764257, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2362955550432133, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6862695301274462, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19696227488413787, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.056905918655462, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7690504064994882, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.9584755749191323, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6525064308309534, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.043634875698371545, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.6665461911586235, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7882204457999875, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.852803808260075, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.570823776729805, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7689547054402428, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0865726915418397, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.22444079470538691, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.6738280968731347, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.288103735434238, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3514308289449719, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5995923946643624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5559457067190504, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1166324134843193, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.19760146393875966, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19696227488413787, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.698545779484342, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28119921746127524, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.0799452478785123, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.660372129259885, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5384720336090889, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.6665461911586235, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0289384468000795, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.40497394607747117, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.0372171088307685, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.140975649164681, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8951325928680862, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.26223520039531206, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.6582842993448743, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9516731708611577, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3742247989584722, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5750706193852257, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5559457067190504, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9813501769614541, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.599478420465473, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.05836252556293664, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.253257218722143, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.37411387499615745, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.5422976591979447, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.923217742935842, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6430154117044279, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.6665461911586235, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7882204457999875, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.597711113065944, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.094037035652791, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7689547054402428, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.07346494354291966, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8741740553126433, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.5670775139452746, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2643133387920573, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5293066963664387, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5750706193852257, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2832408399764257, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9813501769614541, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.40921739139404245, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19696227488413787, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.698545779484342, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28119921746127524, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.9584755749191323, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8618297652133592, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.043634875698371545, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.6665461911586235, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7882204457999875, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.9146649655657793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.8382786003200122, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.433500553547118, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8951325928680862, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.26223520039531206, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.121095714933455, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9516731708611577, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.18654524843544, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5750706193852257, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5559457067190504, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5254898987950432, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2190010773129805, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.05836252556293664, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.253257218722143, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5482544913718318, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.948302563953431, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.923217742935842, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6430154117044279, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.6665461911586235, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7882204457999875, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.852803808260075, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.094037035652791, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1512518478605984, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8951325928680862, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.26223520039531206, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.4065599507168587, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1124884063242364, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.18654524843544, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32691398451668563, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8190742072944057, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9813501769614541, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16814371351269078, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.05836252556293664, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.253257218722143, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28119921746127524, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2845572335252213, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.923217742935842, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0926835797728036, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.6665461911586235, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7882204457999875, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7499639896382282, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.094037035652791, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.433500553547118, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8951325928680862, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8741740553126433, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.6738280968731347, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9516731708611577, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.18654524843544, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5750706193852257, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10413531084870942, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4143940533174496, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9334882836818772, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2848507707751474, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.0077913434792913, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28119921746127524, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.0799452478785123, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.660372129259885, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.3038463393040267, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.6665461911586235, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0289384468000795, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.852803808260075, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.090109071104328, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8319159802971455, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.07346494354291966, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8741740553126433, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.6738280968731347, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.403687711172472, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3514308289449719, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5750706193852257, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5559457067190504, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1149627717398283, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9334882836818772, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1320501102647879, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.6549116153548649, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28119921746127524, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.0799452478785123, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.660372129259885, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.3038463393040267, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.6665461911586235, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0289384468000795, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5326782700785199, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.8382786003200122, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.011063842589582, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0210413348063283, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.38862943995591404, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.6738280968731347, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.403687711172472, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3514308289449719, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5750706193852257, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5559457067190504, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9813501769614541, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9334882836818772, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7290241696309301, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8790904582476928, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28119921746127524, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.7481334098378585, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.660372129259885, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.3038463393040267, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.6665461911586235, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0289384468000795, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0178071702556761, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21265863779324556, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.09173412564993441, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9025687472097838, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.22444079470538691, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.5670775139452746, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47470917116855477, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3514308289449719, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5995923946643624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2832408399764257, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1166324134843193, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.27538887829697045, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19696227488413787, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.4115447943119896, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7690504064994882, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.12267040593864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8618297652133592, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6348886179624631, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.6665461911586235, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7882204457999875, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2872973147280544, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.673397055542587, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.509651637758695, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9876441503488783, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5882793416284782, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0391291156378322, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3002909310820174, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6283030582639872, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.38394726375700333, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3028456356194456, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.382657137815081, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8349273601222547, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6317729520139208, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.11419446883805301, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1889638865822119, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.610685300025043, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2919078655795906, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.17787929099370475, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0876050287938948, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.40984369343443017, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.243137352762597, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.073702160859873, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.509651637758695, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4400826848335524, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5882793416284782, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5556152358329973, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3002909310820174, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1357162677174824, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.38394726375700333, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3028456356194456, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.382657137815081, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.567295167404201, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8661473417825157, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.002923128025036484, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6863530930851034, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.610685300025043, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.169342899514422, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8218006831332327, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0876050287938948, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9949120524640731, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.243137352762597, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0479695312752981, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.823954728248635, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4400826848335524, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5882793416284782, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0391291156378322, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9218296890701576, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1357162677174824, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8792251683715311, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7370306390604913, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.884226168769397, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.567295167404201, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9825091083750892, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5516154995993957, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6863530930851034, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.610685300025043, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.169342899514422, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.48209947935437175, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0876050287938948, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4538865331237408, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.243137352762597, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0479695312752981, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.509651637758695, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9876441503488783, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1534091598875837, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7898101687973678, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3002909310820174, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.15799629775784557, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.26257586016161943, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3028456356194456, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3917230618906888, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8349273601222547, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6317729520139208, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.261999179836699, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9787570964692296, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.3789544067936377, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2919078655795906, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.17787929099370475, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8155492624354909, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.40984369343443017, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.427995792900443, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.03859122914142, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.477506010710364, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1539684150072103, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5835602396068429, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1577510376893598, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9218296890701576, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1357162677174824, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.070889422784783, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3028456356194456, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.382657137815081, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.567295167404201, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8098960076289141, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.002923128025036484, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9991091066186691, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.9510260208101338, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7955062701304076, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3073961607722287, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.113963544399234, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.40984369343443017, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9738146895935604, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5142617430874978, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.509651637758695, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9876441503488783, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5882793416284782, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.395721793726713, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3002909310820174, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6283030582639872, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.38394726375700333, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3028456356194456, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.382657137815081, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7683955599266532, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6317729520139208, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.11419446883805301, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1889638865822119, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.610685300025043, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2919078655795906, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.17787929099370475, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0876050287938948, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.40984369343443017, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.243137352762597, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1304481604225165, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0761813232731363, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8351084955003927, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4827329986208032, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0378709087724722, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1857698170846094, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5773315090782762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.27064637773495737, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7161654179144005, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5843468936196787, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.42645641901665815, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5385532387588654, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.42049232894682487, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.07788738098018722, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5432777138452525, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2385587182422848, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32230340116091316, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.687177079488017, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.031990691840343644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.10513616645963633, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.46854830621952925, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0761813232731363, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8351084955003927, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4827329986208032, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0378709087724722, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1857698170846094, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5773315090782762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.27064637773495737, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7494995894453826, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5843468936196787, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8356688705799393, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2436624596712217, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.42049232894682487, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.07788738098018722, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5432777138452525, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7546430096590993, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32230340116091316, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9115147815029359, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.031990691840343644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.10513616645963633, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.46854830621952925, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0761813232731363, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.153690626802713, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.13498819617841407, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0378709087724722, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5042316393977648, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5503683687594487, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.27064637773495737, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7161654179144005, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6109443046656029, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8356688705799393, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2436624596712217, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.42049232894682487, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.07788738098018722, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7041350610900816, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2385587182422848, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32230340116091316, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9115147815029359, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.031990691840343644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1538137269714514, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.46854830621952925, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0761813232731363, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7367570807759005, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4827329986208032, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0378709087724722, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.076885163703173, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5773315090782762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5072396443848852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0757672100213669, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.323637991204286, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8356688705799393, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2436624596712217, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.42049232894682487, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5352424737854542, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8211689624508138, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2385587182422848, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32230340116091316, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9115147815029359, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.031990691840343644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.10513616645963633, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.008015775240375278, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8508476243177134, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5114474169241605, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4827329986208032, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0378709087724722, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4341483026242146, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5773315090782762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.27064637773495737, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7161654179144005, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5843468936196787, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8356688705799393, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6214965322818853, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.42049232894682487, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.07788738098018722, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4215694553346394, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2385587182422848, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32230340116091316, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7600649872396867, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.031990691840343644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.10513616645963633, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.15295846878715302, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.194086160292867, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8351084955003927, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4827329986208032, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0378709087724722, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.017468707821296, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5773315090782762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.27064637773495737, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6947894841599, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5843468936196787, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.46033794357993424, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2436624596712217, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.42049232894682487, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.07788738098018722, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3643846783962617, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2385587182422848, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32230340116091316, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.848826851836632, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.031990691840343644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.10513616645963633, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.46854830621952925, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.380156943084647, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8351084955003927, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4827329986208032, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0378709087724722, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1857698170846094, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5773315090782762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.27064637773495737, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7161654179144005, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.625325215836238, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4547858807209538, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4750522985754465, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.42049232894682487, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.07788738098018722, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5432777138452525, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2385587182422848, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32230340116091316, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9115147815029359, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.031990691840343644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.10513616645963633, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.46854830621952925, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0761813232731363, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8351084955003927, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4827329986208032, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0378709087724722, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1857698170846094, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7218738626561425, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.27064637773495737, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7161654179144005, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5843468936196787, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.05932955623990088, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2436624596712217, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.42049232894682487, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.23711833940078647, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5432777138452525, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5210249040798323, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32230340116091316, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9115147815029359, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.12046771096724676, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.10513616645963633, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.46854830621952925, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0761813232731363, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.1818416388388386, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1561944276573055, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0378709087724722, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1857698170846094, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5773315090782762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4152345458001454, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3846693667865404, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5843468936196787, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8356688705799393, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2436624596712217, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.42049232894682487, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.07788738098018722, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5432777138452525, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2385587182422848, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32230340116091316, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9115147815029359, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.031990691840343644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.10513616645963633, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.19521073530559968, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3422231614599434, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8351084955003927, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2745373409685474, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0378709087724722, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1857698170846094, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2101069277287004, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.27064637773495737, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.368444955914602, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5843468936196787, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8356688705799393, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2436624596712217, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7364424151617168, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6208548761388101, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.846453756654389, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2385587182422848, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32230340116091316, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9115147815029359, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.031990691840343644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.10513616645963633, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.46854830621952925, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0761813232731363, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.736159396147855, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4827329986208032, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0378709087724722, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1857698170846094, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5773315090782762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4904785424385273, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7161654179144005, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1499860488639486, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8356688705799393, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2436624596712217, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.42049232894682487, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3302991379824977, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7529688680749957, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.816788509579564, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32230340116091316, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3166723028482217, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.031990691840343644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.10513616645963633, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.03287265532928885, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0761813232731363, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8351084955003927, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4827329986208032, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0378709087724722, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1857698170846094, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5773315090782762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.27064637773495737, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7161654179144005, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5843468936196787, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8356688705799393, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3283819403360671, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.42049232894682487, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.07788738098018722, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8350698364900573, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2385587182422848, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.21470769101014206, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9115147815029359, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.031990691840343644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.10513616645963633, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.46854830621952925, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0761813232731363, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2084530447793238, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4827329986208032, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0378709087724722, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1857698170846094, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5773315090782762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.27064637773495737, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7161654179144005, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5843468936196787, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8356688705799393, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2436624596712217, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.42049232894682487, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.07788738098018722, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5295666292246681, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2385587182422848, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32230340116091316, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9115147815029359, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.031990691840343644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2971415062908179, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.08501286906738126, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0761813232731363, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8351084955003927, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4827329986208032, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9433698189026503, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1857698170846094, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5773315090782762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4448028684990874, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7161654179144005, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5843468936196787, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8356688705799393, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2436624596712217, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4978845387580516, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.07788738098018722, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5432777138452525, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2385587182422848, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0415540836914965, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1535645867742184, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.031990691840343644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.10513616645963633, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.46854830621952925, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0761813232731363, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8351084955003927, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.08320160728963505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0378709087724722, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1857698170846094, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5773315090782762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.27064637773495737, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9472604628103815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5843468936196787, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8356688705799393, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1817834760332566, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3458266690951679, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.07788738098018722, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8044381238066849, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2385587182422848, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9105506050646025, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9115147815029359, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.031990691840343644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.10513616645963633, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7027029835665413, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0761813232731363, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7968792115070342, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4827329986208032, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0378709087724722, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3223456495599035, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5773315090782762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.27064637773495737, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.962958908117767, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5843468936196787, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8356688705799393, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2436624596712217, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.12022273981272358, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.07788738098018722, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5752355208884499, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2385587182422848, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32230340116091316, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9115147815029359, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.031990691840343644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.10513616645963633, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.46854830621952925, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.892194731509493, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.011981334890196, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0406651758754237, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0378709087724722, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.135036600205683, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5773315090782762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7166697352600555, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7161654179144005, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5843468936196787, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8356688705799393, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.44568279084935053, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.42049232894682487, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.47033299529402994, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5432777138452525, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2385587182422848, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32230340116091316, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.028210387825312155, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.18702502516671143, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.10513616645963633, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.46854830621952925, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6513580280876723, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8351084955003927, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24768653125492823, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5908916055875664, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1857698170846094, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5773315090782762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.27064637773495737, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7161654179144005, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9982409281698912, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8356688705799393, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2436624596712217, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.42049232894682487, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.839660410311832, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5432777138452525, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2385587182422848, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32230340116091316, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9115147815029359, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.031990691840343644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.10513616645963633, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.46854830621952925, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9818072706568564, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8351084955003927, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.638627380559619, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.160566785385363, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1857698170846094, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5773315090782762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.27064637773495737, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7161654179144005, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9940899119677438, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2061313727710234, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.519482529820433, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.42049232894682487, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.07788738098018722, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5432777138452525, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2385587182422848, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32230340116091316, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9115147815029359, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.031990691840343644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.10513616645963633, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.46854830621952925, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0761813232731363, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8351084955003927, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.06310991016361517, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0378709087724722, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1857698170846094, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5773315090782762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.27064637773495737, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7161654179144005, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5843468936196787, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8356688705799393, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2436624596712217, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.42049232894682487, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.07788738098018722, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5432777138452525, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2385587182422848, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32230340116091316, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9171493070060792, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.031990691840343644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2778566939479268, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.46854830621952925, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0761813232731363, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8351084955003927, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.29391479860430003, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0378709087724722, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.463223160640347, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.968161704305334, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.27064637773495737, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7161654179144005, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5843468936196787, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13619306854198032, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2436624596712217, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.42049232894682487, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.07788738098018722, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5432777138452525, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5335465512278046, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2885112345676124, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9115147815029359, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.031990691840343644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.10513616645963633, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.46854830621952925, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0761813232731363, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8351084955003927, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.443266126706912, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0378709087724722, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1857698170846094, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5773315090782762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.027506922750068136, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7161654179144005, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5843468936196787, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2970239353154738, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2436624596712217, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6850403254944636, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.07788738098018722, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5432777138452525, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2385587182422848, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.06881615285125425, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6021223963598172, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.031990691840343644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17589405475457429, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.46854830621952925, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.08581913141143804, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8351084955003927, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4827329986208032, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.233497400870946, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9813217594179275, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.495013538992947, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.27064637773495737, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7161654179144005, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5843468936196787, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8356688705799393, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2436624596712217, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8019526489539848, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.048498650704537766, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0495333341040773, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2385587182422848, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32230340116091316, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9115147815029359, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.031990691840343644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1828118576383496, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.04422092949368478, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.012024892054248532, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3225455387803762, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6162973538288481, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4865205124850094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19397879535698404, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7770687869794635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7997824927957726, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.315909360027689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.838274207653134, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6348959482503537, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.21289749844595324, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2519572461567834, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9681848464078364, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7397215565913983, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.831162091344246, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2245735291345585, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5306076921328399, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.37298794955478587, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.05907750104091625, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5090711221981795, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.012024892054248532, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3225455387803762, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6777060250369789, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4865205124850094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18941008256455832, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5062162604116999, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7997824927957726, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.315909360027689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3681849623258411, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.03508070984163303, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7508420409577081, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2519572461567834, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9681848464078364, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7397215565913983, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7959914992191672, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2245735291345585, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.04072441700871865, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.37298794955478587, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5910486581508163, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.45310481696541105, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.012024892054248532, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3225455387803762, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6777060250369789, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4865205124850094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.20909841064661688, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.561117873300869, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7997824927957726, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.210868804713951, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.19744745055234, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.03508070984163303, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.21289749844595324, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09954188343410414, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9681848464078364, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9617616491567441, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.2459322654950524, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.355102831025874, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.02589231973183624, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.37298794955478587, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5910486581508163, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9699218422383113, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.04905663814276816, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3225455387803762, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6777060250369789, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5034027493411398, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08673043697340554, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.548654573189524, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7997824927957726, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.315909360027689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4229561069596541, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.06837993402458568, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.21289749844595324, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3020076104086713, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5148341869364783, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7397215565913983, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.831162091344246, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2245735291345585, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.04072441700871865, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.37298794955478587, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5910486581508163, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9699218422383113, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.012024892054248532, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3225455387803762, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6777060250369789, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4865205124850094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19397879535698404, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7770687869794635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7997824927957726, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.315909360027689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.19744745055234, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.03508070984163303, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.13086040396880694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2519572461567834, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9681848464078364, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7397215565913983, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.831162091344246, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2245735291345585, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.04072441700871865, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.37298794955478587, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5910486581508163, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9699218422383113, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.012024892054248532, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.25442837172125243, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6777060250369789, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6034334517244845, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19397879535698404, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7770687869794635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7997824927957726, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.315909360027689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.19744745055234, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.223819036090527, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.21289749844595324, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2519572461567834, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9681848464078364, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7521088865895963, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.831162091344246, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2245735291345585, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3322873820921917, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.11004961414350078, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5910486581508163, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9699218422383113, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.012024892054248532, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.37889526081481095, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6777060250369789, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4865205124850094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19397879535698404, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7770687869794635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7997824927957726, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0900760016627262, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6994739194899138, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.03508070984163303, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.21289749844595324, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2519572461567834, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9681848464078364, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3373788566681244, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.831162091344246, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2245735291345585, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16034709824830234, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.37298794955478587, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5910486581508163, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9699218422383113, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.44243124986444293, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3225455387803762, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3623597873843529, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4865205124850094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19397879535698404, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14275778894173818, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7997824927957726, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.315909360027689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.19744745055234, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9886434364931664, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.21289749844595324, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2519572461567834, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9681848464078364, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7397215565913983, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.7401225529622537, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2245735291345585, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.04072441700871865, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.37298794955478587, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5910486581508163, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4731055613578264, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.006219551418208627, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3225455387803762, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6777060250369789, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4865205124850094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19397879535698404, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7770687869794635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7997824927957726, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.315909360027689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.166236849408825, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.03508070984163303, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.21289749844595324, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2519572461567834, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9681848464078364, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4581262665825012, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.8459637164163731, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2245735291345585, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.04072441700871865, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.37298794955478587, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.10707299005012894, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3515466306447165, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.012024892054248532, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.817922400441368, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6777060250369789, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4865205124850094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19397879535698404, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.21043828772179318, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3836363759568409, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9195192661026576, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.19744745055234, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.03508070984163303, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.21289749844595324, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2519572461567834, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9681848464078364, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.03532746651846308, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.831162091344246, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2245735291345585, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.04072441700871865, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.37298794955478587, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5910486581508163, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9699218422383113, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.012024892054248532, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7300962395005843, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6777060250369789, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4865205124850094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19397879535698404, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7770687869794635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7997824927957726, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.315909360027689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.150829241562438, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.27285166661247073, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.21289749844595324, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2519572461567834, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9681848464078364, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7397215565913983, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.8255727732898972, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2245735291345585, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.04072441700871865, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.37298794955478587, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5910486581508163, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7986986609574844, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.012024892054248532, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09173225995976353, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6777060250369789, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4865205124850094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19397879535698404, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7770687869794635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7997824927957726, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.315909360027689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.19744745055234, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.03508070984163303, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.028450228846766956, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2519572461567834, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9681848464078364, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1242548712586276, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.831162091344246, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7026854648207603, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.04072441700871865, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.37298794955478587, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5889386909401995, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9699218422383113, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.012024892054248532, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8758022654354423, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6777060250369789, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4865205124850094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19397879535698404, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0685294982865836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.744022559822149, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.315909360027689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8689976399019363, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.14166820905763142, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.21289749844595324, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2519572461567834, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9681848464078364, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7397215565913983, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.831162091344246, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8541148373056786, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.04072441700871865, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9699445835909982, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5910486581508163, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4156638284625633, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.012024892054248532, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3225455387803762, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6777060250369789, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4865205124850094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19397879535698404, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7770687869794635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7997824927957726, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.315909360027689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.19744745055234, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5855740281530509, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.21289749844595324, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2519572461567834, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9681848464078364, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5427832413304958, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6898393002480507, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2245735291345585, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.04072441700871865, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.37298794955478587, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5910486581508163, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0233586629169789, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13197865334270442, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.343870576442217, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6777060250369789, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06871485867171395, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19397879535698404, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7770687869794635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7997824927957726, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.73314400899565, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1450800189288777, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.03508070984163303, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.21289749844595324, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2519572461567834, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9681848464078364, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3714384131348147, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.5933962353265256, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9649875277199422, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.04072441700871865, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.34325656523628545, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2516353878218206, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9699218422383113, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.012024892054248532, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3225455387803762, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6327956142404365, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4865205124850094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19397879535698404, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7770687869794635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.042369055095099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7077426580045636, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.19744745055234, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.00039365326318389904, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.21289749844595324, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2519572461567834, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9681848464078364, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7397215565913983, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.292579991714276, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2245735291345585, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.04072441700871865, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.37298794955478587, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5910486581508163, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9699218422383113, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.012024892054248532, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.040991572026408574, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15582402948589902, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4865205124850094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19397879535698404, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7770687869794635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7997824927957726, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.315909360027689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.19744745055234, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.21084824273532624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.21289749844595324, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2519572461567834, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9681848464078364, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7397215565913983, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.831162091344246, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.700299329013442, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.04072441700871865, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5584219224513445, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5910486581508163, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9699218422383113, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1778299364770676, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.49070142499250696, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6777060250369789, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8480756019085007, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19397879535698404, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7770687869794635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.371412015444835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.315909360027689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.19744745055234, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.03508070984163303, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.21289749844595324, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2519572461567834, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9681848464078364, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8028076239434487, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.831162091344246, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2245735291345585, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3452242852275538, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.37298794955478587, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5910486581508163, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.804213219938704, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.012024892054248532, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3225455387803762, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6777060250369789, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4865205124850094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19397879535698404, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7770687869794635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7997824927957726, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.315909360027689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.19744745055234, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.03508070984163303, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.21289749844595324, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.20988935000065373, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9681848464078364, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7397215565913983, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.831162091344246, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2245735291345585, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.04072441700871865, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.37298794955478587, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.23093179192273927, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8085493773276464, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.012024892054248532, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3225455387803762, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.158467299067095, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4865205124850094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19397879535698404, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22334765463102924, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7997824927957726, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.315909360027689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.19744745055234, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.03508070984163303, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.21289749844595324, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5285143887457073, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9681848464078364, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.618757324711385, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.677096665375834, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2245735291345585, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.04072441700871865, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.37298794955478587, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5910486581508163, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.24766546839749948, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.012024892054248532, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3225455387803762, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6777060250369789, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4865205124850094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1529643224865294, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0456963959377796, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7997824927957726, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.315909360027689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.19744745055234, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.03508070984163303, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.21289749844595324, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.43624734887725225, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9681848464078364, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7397215565913983, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.0042585858678232, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2245735291345585, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3605429630237727, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.37298794955478587, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.30207231578374055, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9699218422383113, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.012024892054248532, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3225455387803762, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6777060250369789, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4865205124850094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19397879535698404, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7770687869794635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7997824927957726, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.315909360027689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1242894924438094, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.03508070984163303, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.16325375293067274, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2519572461567834, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.48792873142917, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7397215565913983, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.831162091344246, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2245735291345585, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.04072441700871865, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0069158676157122, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4999128586441265, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9971133165438781, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8692906788828677, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3225455387803762, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8914290147036295, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5700431034955421, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.14020107854499414, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7770687869794635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5003459996437436, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.009568851369532838, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.19744745055234, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.03508070984163303, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1898269978105562, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7047610955615045, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9681848464078364, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7397215565913983, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.831162091344246, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2245735291345585, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.04072441700871865, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.37298794955478587, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5910486581508163, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9699218422383113, enabled: true}
species:
  - id: 43
    best_fitness: 1.6898265817498626
    last_improved: 23
    created: 23
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10054, 10055, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10067, 10069, 10071]
    representative:
      id: 9914
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.0761813232731363, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.3885851890748597, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.8228350730045573, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.686685477425946, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.7217004899717687, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.263456811709756, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.6585864186368411, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.4601156788048639, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.5843468936196787, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.3475347607410719, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.2436624596712217, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.42049232894682487, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.092797789458131, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.2362744113118183, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.2360975829329979, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 2.3824295268682167, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 2.1075736964013965, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.341687828986676, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.12205008723126554, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.9463377038621474, enabled: true}
  - id: 125
    best_fitness: 1.6898265817498626
    last_improved: 93
    created: 80
    members: [10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016]
    representative:
      id: 9917
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.2995099126139916, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.6743438896318468, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.5953012389166652, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.9020216855413166, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.6026133986624804, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.6882377581701993, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 5.550774056175078, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.9426438054743096, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.1498325858720198, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.4940274186739397, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.6864913355437289, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.7533486662115232, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.049723065755509194, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.6822272299141445, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.4748702802296334, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.328784867415568, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.4414526327610333, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.20615383824051658, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.6049212317011907, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.8245813466038641, enabled: true}
  - id: 133
    best_fitness: 1.6898265817498626
    last_improved: 89
    created: 84
    members: [10017, 10018, 10019, 10021, 10022, 10023, 10024, 10025]
    representative:
      id: 9932
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.5723974495899287, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.7471421800657969, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.2544159983116876, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.5119008115855689, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.7749534536972218, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.38925806699807153, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.1788658576796307, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.3277580326791925, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 3.343691702501435, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.8148782192821118, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.24850217276671283, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.48914430135456555, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.9480181805901955, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.42433922323183826, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 3.25309810542701, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.34533372923858996, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.6059756494435289, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.7500723394149706, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.5288676097412628, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.8412115255562425, enabled: true}
  - id: 134
    best_fitness: 1.6898265817498626
    last_improved: 87
    created: 84
    members: [10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10081, 10082, 10088, 10094, 10095, 10097]
    representative:
      id: 9949
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.04429597586751338, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.14699909817803292, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.16437194252688836, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.30504000860838526, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.19397879535698404, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.1643502146505322, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.2729102681518605, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.24674822169100796, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.19744745055234, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.9626651326734521, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.061456777893451886, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -2.886281296497113, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.176009049714089, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.4895394600567188, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.831162091344246, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.2245735291345585, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 3.376814708538987, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.21804461205228576, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.5910486581508163, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.3510039791173396, enabled: true}
  - id: 136
    best_fitness: 1.6898265817498626
    last_improved: 86
    created: 85
    members: [10036, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10047]
    representative:
      id: 9963
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.09173412564993441, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.9025687472097838, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.22444079470538691, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.5670775139452746, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.47470917116855477, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.3514308289449719, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.5995923946643624, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.2832408399764257, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.1166324134843193, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.27538887829697045, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.19696227488413787, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -2.4115447943119896, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.7690504064994882, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.9584755749191323, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.8618297652133592, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.043634875698371545, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 3.6665461911586235, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.7882204457999875, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.852803808260075, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -4.0372171088307685, enabled: true}
  - id: 141
    best_fitness: 1.6898265817498626
    last_improved: 90
    created: 90
    members: [10048, 10049, 10050, 10051, 10052, 10053]
    representative:
      id: 9976
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.35498359840150684, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.7605077971991392, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.6271415370600006, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.0391291156378322, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.3002909310820174, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.6283030582639872, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.38394726375700333, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.3028456356194456, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.382657137815081, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.8349273601222547, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.6317729520139208, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.7713709873568262, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.2236605886604865, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 3.610685300025043, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.28176510995939563, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.5987427090968602, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.09587178046800325, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.40984369343443017, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 2.243137352762597, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.073702160859873, enabled: true}
  - id: 148
    best_fitness: 1.6898265817498626
    last_improved: 99
    created: 99
    members: [10056, 10066, 10068, 10070, 10072, 10073, 10074, 10075, 10076]
    representative:
      id: 9909
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.0761813232731363, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.8351084955003927, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.4827329986208032, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.0378709087724722, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.1857698170846094, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.5773315090782762, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.27064637773495737, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.7161654179144005, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.5843468936196787, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.8356688705799393, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.2436624596712217, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.42049232894682487, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.07788738098018722, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.5432777138452525, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.2385587182422848, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.32230340116091316, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.9115147815029359, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.031990691840343644, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.10513616645963633, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.46854830621952925, enabled: true}
  - id: 149
    best_fitness: 1.6898265817498626
    last_improved: 99
    created: 99
    members: [10077, 10078, 10079, 10080, 10083, 10084, 10085, 10086, 10087, 10089, 10090, 10091, 10092, 10093, 10096, 10098, 10099]
    representative:
      id: 9957
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.012024892054248532, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.3225455387803762, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.6777060250369789, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.4865205124850094, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.19397879535698404, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.7770687869794635, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.7997824927957726, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.315909360027689, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.19744745055234, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.03508070984163303, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.21289749844595324, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.2519572461567834, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.9681848464078364, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.7397215565913983, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.831162091344246, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.2245735291345585, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.04072441700871865, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.37298794955478587, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.5910486581508163, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.9699218422383113, enabled: true}
  - id: 150
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10020]
    representative:
      id: 10020
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.8806751329881792, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.7471421800657969, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.6040007602512225, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.11621918646343143, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.0874963290962207, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.7142281583357758, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.1788658576796307, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.703986970881045, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.017005562866893698, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.1214489752743835, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.24850217276671283, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.7323495197837155, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.03036219691536768, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.42433922323183826, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 2.3854888417069464, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.5760060238071623, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.39858899700996064, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.7500723394149706, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.03427721780363502, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.40690911077275027, enabled: true}
  - id: 151
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10037, 10046]
    representative:
      id: 10037
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.7689547054402428, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.07346494354291966, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.32110128551336414, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.6738280968731347, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.403687711172472, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.3514308289449719, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.5750706193852257, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.5559457067190504, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.9813501769614541, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.9334882836818772, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.19696227488413787, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.698545779484342, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.28119921746127524, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.47006140524682083, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.660372129259885, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 3.3038463393040267, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 3.99445532396412, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.0289384468000795, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.40497394607747117, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -3.8382786003200122, enabled: true}
champion:
  fitness: 1.6898265817498626
  generation: 2
  genome:
    id: 251
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7119798143170579, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.18983321877255288, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.26295862162774886, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.49471543413567365, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08263094676317051, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9007459256367669, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32733525932030516, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4271454852587976, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5621741777915432, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9811142078004935, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6171448025897794, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.43191818984548536, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6908780057793871, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.342145296312668, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5281989925987285, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.687740435368817, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4618402549059857, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.616751688612842, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.48617881286831, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.671306007293808, enabled: true}
history:
  - [0, 0.5881525714895751, 0.025461966210217287, 0.11192343269464876, 0, 56, 4, 6, 20, 0]
  - [1, 0.6824221726706863, 0.08027530302088681, 0.18596540646146653, 0, 170, 6, 6, 20, 0]
  - [2, 1.6898265817498626, 0.16842489717512948, 0.3497231458408607, 0, 251, 6, 6, 20, 0]
  - [3, 1.6898265817498626, 0.35836464876196017, 0.485692554780879, 0, 300, 10, 6, 20, 0]
  - [4, 1.6898265817498626, 0.40135347562667223, 0.45096654624791016, 0, 400, 7, 6, 20, 0]
  - [5, 1.6898265817498626, 0.6738113394240247, 0.6201017165878809, 0, 500, 7, 6, 20, 0]
  - [6, 1.6898265817498626, 0.5067209319020661, 0.4460468935541728, 0, 600, 4, 6, 20, 0]
  - [7, 1.6898265817498626, 0.5531152652575588, 0.45027749675651085, 0, 700, 4, 6, 20, 0]
  - [8, 1.6898265817498626, 0.5016840865106658, 0.5277997736197695, 0, 800, 5, 6, 20, 0]
  - [9, 1.6898265817498626, 0.5715662962954992, 0.4824571987068316, 0, 900, 7, 6, 20, 0]
  - [10, 1.6898265817498626, 0.6521739006446716, 0.5220082260772673, 0, 1000, 5, 6, 20, 0]
  - [11, 1.6898265817498626, 0.5668494030612554, 0.4922246679239289, 0, 1100, 9, 6, 20, 0]
  - [12, 1.6898265817498626, 0.6052261732670731, 0.4843809510138343, 0, 1200, 12, 6, 20.01, 0.01]
  - [13, 1.6898265817498626, 0.648635011510272, 0.5341210532277111, 0, 1300, 15, 6, 20, 0]
  - [14, 1.6898265817498626, 0.6192679105665799, 0.5665509715694341, 0, 1400, 14, 6, 20, 0]
  - [15, 1.6898265817498626, 0.565996653416903, 0.5112628023197069, 0, 1500, 12, 6, 20, 0]
  - [16, 1.6898265817498626, 0.6406867688264879, 0.4859559980760784, 0, 1600, 13, 6, 20, 0]
  - [17, 1.6898265817498626, 0.7238390578925139, 0.6147040123015773, 0, 1700, 12, 6, 20, 0]
  - [18, 1.6898265817498626, 0.6900241771886715, 0.5481890406861402, 0, 1800, 13, 6, 20.01, 0.01]
  - [19, 1.6898265817498626, 0.7164259381612798, 0.5868900159920805, 0, 1900, 11, 6, 20, 0]
  - [20, 1.6898265817498626, 0.6003298593700844, 0.5176140792095439, 0, 2000, 11, 6, 20, 0]
  - [21, 1.6898265817498626, 0.7253130866917491, 0.5723766255378381, 0, 2100, 11, 6, 20, 0]
  - [22, 1.6898265817498626, 0.6624200303152356, 0.602879154530096, 0, 2200, 10, 6, 20, 0]
  - [23, 1.6898265817498626, 0.8120682164736263, 0.5851030004910232, 0, 2300, 12, 6, 20, 0]
  - [24, 1.6898265817498626, 0.7774740523911322, 0.6584558601474872, 0, 2400, 8, 6, 20, 0]
  - [25, 1.6898265817498626, 0.7798590867557212, 0.581873163714007, 0, 2500, 8, 6, 20, 0]
  - [26, 1.6898265817498626, 0.808814851909197, 0.5952965526317626, 0, 2600, 8, 6, 20, 0]
  - [27, 1.6898265817498626, 0.77549256593428, 0.5903902911942226, 0, 2700, 10, 6, 20, 0]
  - [28, 1.6898265817498626, 0.6845382111954573, 0.5774481215237143, 0, 2800, 9, 6, 20, 0]
  - [29, 1.6898265817498626, 0.6796698961653518, 0.5907293357225395, 0, 2900, 6, 6, 20, 0]
  - [30, 1.6898265817498626, 0.7134381731768223, 0.5994172476682331, 0, 3000, 6, 6, 20.01, 0.01]
  - [31, 1.6898265817498626, 0.7527634348787049, 0.6412116573664852, 0, 3100, 7, 6, 20, 0.01]
  - [32, 1.6898265817498626, 0.7507292037380718, 0.6295110467614617, 0, 3200, 8, 6, 20, 0]
  - [33, 1.6898265817498626, 0.6991409769666269, 0.6309648537010456, 0, 3300, 8, 6, 20, 0]
  - [34, 1.6898265817498626, 0.7006756313600294, 0.5704107786800595, 0, 3400, 5, 6, 20, 0]
  - [35, 1.6898265817498626, 0.6591927017025004, 0.5548709516249503, 0, 3500, 12, 6, 20, 0]
  - [36, 1.6898265817498626, 0.6148305710868757, 0.5499816971796306, 0, 3600, 9, 6, 20, 0]
  - [37, 1.6898265817498626, 0.5974607987961685, 0.477155329271711, 0, 3700, 13, 6, 20, 0]
  - [38, 1.6898265817498626, 0.7010478710236705, 0.5590508804721681, 0, 3800, 11, 6, 20, 0]
  - [39, 1.6898265817498626, 0.6996477627053547, 0.51918527051184, 0, 3912, 12, 6, 20, 0]
  - [40, 1.6898265817498626, 0.853788150464072, 0.635727321891945, 0, 4001, 9, 6, 20, 0]
  - [41, 1.6898265817498626, 0.6848853072041041, 0.5949545920791965, 0, 4100, 10, 6, 20.01, 0.01]
  - [42, 1.6898265817498626, 0.6912666942902758, 0.5266138089712132, 0, 4200, 10, 6, 20, 0]
  - [43, 1.6898265817498626, 0.6468045734861686, 0.5348924749460187, 0, 4300, 11, 6, 20, 0]
  - [44, 1.6898265817498626, 0.7324987937943647, 0.5880440532402401, 0, 4400, 12, 6, 20.01, 0.01]
  - [45, 1.6898265817498626, 0.6787995219376546, 0.5864068240742158, 0, 4500, 11, 6, 20, 0]
  - [46, 1.6898265817498626, 0.7293737302292813, 0.5470555134922929, 0, 4600, 12, 6, 20, 0]
  - [47, 1.6898265817498626, 0.7563767847325192, 0.58321168549953, 0, 4700, 11, 6, 20, 0]
  - [48, 1.6898265817498626, 0.7232523478429553, 0.6118033200970029, 0, 4800, 9, 6, 20, 0]
  - [49, 1.6898265817498626, 0.9218964679721259, 0.6334840637119162, 0, 4900, 10, 6, 20, 0]
  - [50, 1.6898265817498626, 0.827749074179212, 0.633947429834322, 0, 5000, 10, 6, 20, 0]
  - [51, 1.6898265817498626, 0.7928888309490993, 0.6118067963209076, 0, 5100, 8, 6, 20, 0]
  - [52, 1.6898265817498626, 0.8221018322670588, 0.6293610587442077, 0, 5200, 7, 6, 20, 0]
  - [53, 1.6898265817498626, 0.8775355896646596, 0.6484112501486481, 0, 5300, 7, 6, 20, 0]
  - [54, 1.6898265817498626, 0.8932304375332367, 0.6411228219239168, 0, 5400, 6, 6, 20, 0]
  - [55, 1.6898265817498626, 0.8143673213712573, 0.6246467648351273, 0, 5500, 8, 6, 20, 0]
  - [56, 1.6898265817498626, 0.8606870807741999, 0.702639234226782, 0, 5600, 8, 6, 20, 0]
  - [57, 1.6898265817498626, 0.8403877686516096, 0.6580273649606014, 0, 5700, 8, 6, 20, 0]
  - [58, 1.6898265817498626, 0.8296616929666052, 0.6807222886077892, 0, 5800, 10, 6, 20, 0]
  - [59, 1.6898265817498626, 0.7886501594616924, 0.6576044718185762, 0, 5900, 11, 6, 20, 0]
  - [60, 1.6898265817498626, 0.9191529649575898, 0.6445715317209386, 0, 6000, 11, 6, 20, 0]
  - [61, 1.6898265817498626, 0.6694134557758299, 0.641422964916072, 0, 6100, 9, 6, 20, 0]
  - [62, 1.6898265817498626, 0.8070194915030728, 0.6120918199614029, 0, 6200, 6, 6, 20, 0]
  - [63, 1.6898265817498626, 0.7664624379226923, 0.6135910469036905, 0, 6300, 8, 6, 20, 0]
  - [64, 1.6898265817498626, 0.8495623670059281, 0.6851237630973174, 0, 6400, 11, 6, 20, 0]
  - [65, 1.6898265817498626, 0.9737453084435833, 0.687952305096147, 0, 6500, 12, 6, 20, 0]
  - [66, 1.6898265817498626, 0.7565445520609105, 0.6473729338538599, 0, 6600, 9, 6, 20, 0]
  - [67, 1.6898265817498626, 0.8189851050364543, 0.6492256538000615, 0, 6700, 8, 6, 20, 0]
  - [68, 1.6898265817498626, 0.791221221129515, 0.6009060662813178, 0, 6800, 8, 6, 20, 0]
  - [69, 1.6898265817498626, 0.88222131809903, 0.6314972040978405, 0, 6900, 9, 6, 20, 0]
  - [70, 1.6898265817498626, 0.9228643909332718, 0.6732762192036152, 0, 7000, 10, 6, 20, 0]
  - [71, 1.6898265817498626, 0.7942667937119562, 0.6202541398736521, 0, 7100, 11, 6, 20, 0]
  - [72, 1.6898265817498626, 0.7796313674212189, 0.60166037207506, 0, 7200, 10, 6, 20, 0]
  - [73, 1.6898265817498626, 0.8219117010374083, 0.5956565720281007, 0, 7300, 11, 6, 20, 0]
  - [74, 1.6898265817498626, 0.7527685303682564, 0.6479741659646525, 0, 7400, 10, 6, 20, 0]
  - [75, 1.6898265817498626, 0.7951187015494292, 0.5759314827620783, 0, 7500, 8, 6, 20, 0]
  - [76, 1.6898265817498626, 0.7563825554608851, 0.6073454257271135, 0, 7600, 11, 6, 20, 0]
  - [77, 1.6898265817498626, 0.6998003452196444, 0.5970777334150728, 0, 7700, 9, 6, 20, 0]
  - [78, 1.6898265817498626, 0.6691269662307888, 0.5553140289423798, 0, 7800, 10, 6, 20, 0]
  - [79, 1.6898265817498626, 0.7296316406208682, 0.5606220098138954, 0, 7900, 9, 6, 20, 0]
  - [80, 1.6898265817498626, 0.7954133959473377, 0.5783390288218172, 0, 8000, 14, 6, 20, 0]
  - [81, 1.6898265817498626, 0.7305498905179411, 0.5780848360659158, 0, 8100, 15, 6, 20, 0]
  - [82, 1.6898265817498626, 0.7866130872044137, 0.6045701215236423, 0, 8200, 12, 6, 20, 0]
  - [83, 1.6898265817498626, 0.7959186970332707, 0.5996391328367799, 0, 8300, 9, 6, 20, 0]
  - [84, 1.6898265817498626, 0.7819393695385094, 0.5585217843180216, 0, 8400, 12, 6, 20, 0]
  - [85, 1.6898265817498626, 0.7282449204426034, 0.5773023573122388, 0, 8508, 11, 6, 20, 0]
  - [86, 1.6898265817498626, 0.7496808228746724, 0.595850704629719, 0, 8600, 9, 6, 20, 0]
  - [87, 1.6898265817498626, 0.7618773524790301, 0.5971376520909619, 0, 8700, 9, 6, 20, 0]
  - [88, 1.6898265817498626, 0.7489688244610562, 0.6088492100297184, 0, 8800, 11, 6, 20, 0]
  - [89, 1.6898265817498626, 0.6908502616255789, 0.6016765872787901, 0, 8900, 11, 6, 20, 0]
  - [90, 1.6898265817498626, 0.8035964569789893, 0.5863168403496015, 0, 9000, 10, 6, 20, 0]
  - [91, 1.6898265817498626, 0.7324197430069761, 0.6054336692294332, 0, 9100, 11, 6, 20, 0]
  - [92, 1.6898265817498626, 0.7976073062885943, 0.653162421676004, 0, 9200, 11, 6, 20, 0]
  - [93, 1.6898265817498626, 0.7542373165861567, 0.6193111246892206, 0, 9300, 11, 6, 20, 0]
  - [94, 1.6898265817498626, 0.7419589585908984, 0.599465582299485, 0, 9400, 10, 6, 20, 0]
  - [95, 1.6898265817498626, 0.7832894873598133, 0.6036468807394189, 0, 9500, 11, 6, 20, 0]
  - [96, 1.6898265817498626, 0.871149491880023, 0.6379979658470868, 0, 9600, 11, 6, 20.01, 0.01]
  - [97, 1.6898265817498626, 0.7959544188468645, 0.6086089852827125, 0, 9700, 9, 6, 20.01, 0.03]
  - [98, 1.6898265817498626, 0.6887600475866826, 0.5979606631610435, 0, 9800, 7, 6, 19.95, 0]
  - [99, 1.6898265817498626, 0.6974475330451497, 0.5732265464156433, 0, 9900, 8, 6, 20, 0]
# checksum 29b85a7cb11a343d
