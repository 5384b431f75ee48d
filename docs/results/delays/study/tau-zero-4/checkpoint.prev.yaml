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

rng: 9382999444359305559 7553988196427206601 13387961281344188326 14166435737755966875 18248473291974527973 3697877888909829574 7200863371455919212 5529772771725732594 17078040132349291086 9278293209917335854 6205579262015147900 106577844187648659 7551546365185178975 7772645715733481558 9241600371376435800 5148521023929120234 9817344827772872621 13488600796014612106 13278356178929749777 7730512020064064914 16031060403866999771 11224589543462473754 14950260912109848806 4590100386204331156 12958497201003076204 3236236105308183996 15944118330220516741 14907516218505932129 5434799546521599916 2756732325563120067 14737172588142755758 8722452449487013789 4395333601591472405 3657738746133991025 547814886831636346 16659616351955220823 11839774311878400221 8962439409014063015 17163351532285588249 11702329635142900985 3654471631720843017 4352746173211742329 4547076695384222937 16627118833471688796 1481066277689965215 13723512965798723118 16604128254465257083 6380082349974400102 15850874483193584567 8767566313900139273 7542125304117379735 2817141851870389820 4106876066351515028 10772990980898170372 1116044095039914717 9047880865504643692 13594261841040345652 14487615928964922508 5608792917573820049 5500536516725963868 2064969018925019377 2903182523412198591 9003974238383328612 6945089164478328090 7801061200982758947 14411852274129445218 6737921120496888342 2424065145465696091 14247505427933200347 16230242716412987264 16258930307178891005 56011324047308413 15949984234496025938 15789706360483470918 14240132096256837996 14848716213517687379 2151028030392662492 7314331891104793675 4176809742781176840 15856126760254734082 8470512697502338500 15237173322746130139 17661831471668943846 16570520397986009364 7952942180769045827 17509604542154057874 8871834129505345519 5958767914096381386 9209210285890257712 13867879649842321405 15545740265261966428 4645831547182633706 11374314769511480138 10162873366066687758 3106116534729561491 14843762206955046935 117746400096769492 4174466355672329177 12793671562767789544 14322206235696547050 13476187880603933414 10209523669999471073 16256456922353000931 16213809874585837223 17341839595427773000 3067437247407418465 11988198160329895479 15703514181012362083 2167008532099292787 8749522246292616806 13035401632810647905 9997193548412700830 7447965878940381262 780687185249792717 6847078012301292608 5866394807959108306 4995988982758399822 12714282142203277077 8787986500682273451 11000149035735604212 12768303128623139304 12732468690358572646 16622924045841690211 2847752634023357647 8914326518945522480 8441023586048919500 17544795182282408859 12617887335629229077 4389480507991777159 12250606570266719036 1717918857785191334 3098210193398288652 14455309448981418780 12164533546322103023 6374080555479394115 1741372935342626472 6274669091211033665 16209078402483453689 848131351064605549 11033795719116598342 348003087346379058 1158944941930032985 10970998406608842744 4107535467443518978 10511005627149231637 1594441449687750030 11617528793281064365 15757411048196758385 11194684970545545736 8269106085913682253 7068464374870079171 2155336620049837275 12217554597891590560 18235678644647579873 2101565996468180858 232321635021056752 14017034835191903042 18371316903325546461 5681975360543828278 7792005234121304637 15981258323592976264 7138128403050611207 1172712177946534124 9069651071551446874 1141166438160156788 11698956250567983052 11414036155600929178 10085464576213612097 17161295155513093864 14743025550204633600 9513352660819188005 7348938605185424158 12977166965632353131 12253402746389859831 14127957782633397972 4246290816723932025 10811507160304249351 11508467874500450023 2440969190850266048 15027141538743448567 13446987881510752983 15625917946219548810 13626397219628973065 8842119040087896129 12657663138674916086 6742291500914250347 9093623298721717637 2693420313335116672 805465058789262745 15694796976238360714 327308710799866693 9179664991451538585 18192878655229974726 1682086050798510428 8559271436367440971 932938246733786367 42299158700151229 17119884816744759782 390576933501094477 14815702326341525977 15921110889444933051 9008305004492769860 5488053171163518569 1260309365484884859 13295919109459717994 15437807038611953412 9945000925207320437 651557864305396868 14231171515610147032 5876575105107806028 11238730786600069570 10886356279491473910 10748115137436526956 16574296006703366545 7923229132296777033 16875241334008198846 7175894902884391666 13325279199360152589 6756314378434086012 5511574156108588974 3774564881309833502 9152057575478923566 11988208761920672264 16649824558113825869 17973406154123837688 4297929600461694822 11830896998865316638 16862013078242194588 9754422759799167851 4466758564881273692 14802258687748829037 2794603594574676039 2041473845972324271 15488819587672768560 12259748893009100939 17064774598792082427 7895794692368264712 7177349765470235894 1996331675162882692 8499575490170633482 1775247756582550148 6616910293854011033 5759278197715714936 978481594558894692 1425977515205831970 15746451880353270041 10116627694677440572 11731640082199067484 6623998858121014044 11084903375779095321 5162617611779439671 8225686141985779327 379851743756808342 12192542075744495252 6009933555519421009 8215360464872932407 11115132254880926677 18437811346899046919 11104724324759005891 13136302262285697791 1709451726981467487 59240695236666864 10218263709118587342 3059377386236015063 9594251557516064963 12280737970083598029 7305246170338975768 18174359564029977697 1384439521933593521 16921750385909124833 12565873921674007948 6004965772476334087 2497311206083838460 7506651870084299840 4790255908366873542 17967552515812913795 3082994858446897738 15384317818780586895 18252293195315172512 7986876563920375778 3975850903503461891 11454024844858681205 1637406385575772616 1612217207835023186 1777119152991541838 17588141292089741335 6596289083641912619 15838696480590188619 859194620543156148 6588716336355356726 17921900531493291575 16570494315774053346 11787504279503423668 5206466501713476768 17888696676794860195 9044330525979512805 13338540093460262158 14884357387500334541 1229944133817114931 7629740739804324239 1834105833083432840 1597143342495929993 12030817013114205238 5071702416165476910 14840488945414422923 3495649176082085503 3854438541075489309 285940711327637867 2671111434393937170 5143229146887706385 14252466048799744011 10137209727615754162 64
next_genome_id: 10000
next_species_id: 207
threshold: 6
innovations:
  next_node: 13
  next_innovation: 28
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 10, 22], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 9, 20], [2, 12, 26], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 11, 24], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [9, 6, 21], [10, 7, 23], [11, 7, 25], [12, 8, 27]]
  splits: [[0, 7, 10], [2, 6, 9], [2, 8, 12], [3, 7, 11]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3516142976978697, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3753673756887268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.36252084233200144, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7549947964673396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4612535611147722, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4069723413204371, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1618030784750389, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8473701538073743, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1837837297400361, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.173146844357048, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22831082837064903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8733735183108824, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1615813214342297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5534907294852899, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0896255992013157, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9661996774027496, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3483394784862206, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.11910357311316977, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9012661506277353, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5597996339785157, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7549947964673396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4612535611147722, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4152436070714619, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9940966333698231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.026495689644188775, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3420241628794474, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5161411029432039, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: -0.7647244434851805, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.09037799488229714, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5505889567994608, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.090804926158682, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.15235139918409044, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8838985637796741, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9815536125372811, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1259889287164484, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5213520514680952, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.19358375065758462, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.386165946673257, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6234342202122911, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9158945300663253, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7823084414892749, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0263608565003004, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5649500930551572, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2086654409928344, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5924689038465911, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8473701538073743, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7756593484329859, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4927086196106992, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22831082837064903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3769225800805043, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1615813214342297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4442553657978083, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9568467573401196, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5661191904182931, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.289151709884835, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4370819588845901, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3753673756887268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5597996339785157, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1272052205916854, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9172910987927779, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.03417838104909948, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8240334638559305, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7634796057527521, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4287272992894489, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: -1.5815416841325214, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.24280836049716392, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.15025442861686178, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.305785298695333, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3331526988797046, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.0036880095118264, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.07316860899378125, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.305729935235924, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.057333466228005836, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2454487468190156, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.23786236390750193, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.151879922228517, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1709825179664588, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.40777275360230264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9503519517886367, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0027242019161409, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4834575864933932, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.427595454633952, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.41103388155696263, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04585136375429777, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.2410197981998965, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.0923086697491193, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22071580611351238, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3156075302279084, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7193054245136634, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.3777556676124396, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3200942050692761, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.441101398433455, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6662672562938814, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.24346167124234563, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2364073718878652, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.152340597686155, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.129435527507089, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4612535611147722, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8885680682087491, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9940966333698231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.475183522216003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5358332301024452, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08772020812646253, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: -0.9015391717683099, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4681670432962971, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8905265399220568, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1656790762786566, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9723341447192024, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.03950763324086576, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9815536125372811, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7080035332847491, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.24053898975544002, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.43796448227123175, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6880990345462088, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9997760361905801, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3899253088064722, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4612535611147722, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.852117688639373, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2379351125124955, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2400019992818672, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1837837297400361, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3588329145450101, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22831082837064903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3741864804394908, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14958508375854257, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5535504690333537, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0896255992013157, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.515493089728161, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3483394784862206, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.24346167124234563, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3753673756887268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4104625818979295, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7549947964673396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1228157261894594, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3180078123607406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7068480038708743, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3094107327687632, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9257954031055635, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5470342423697339, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9117360793808005, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22831082837064903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3436229428765334, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2586960828175856, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6830599532436886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6312604055158688, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7080035332847491, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.207302480391727, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7877199227189546, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30175466183251, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1162515209757204, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6916664417787927, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2026561022898092, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2677553416273666, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15260525593031593, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0705966044355747, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2400019992818672, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1872056064273414, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.173146844357048, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22831082837064903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.41229432836648344, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1615813214342297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5534907294852899, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0896255992013157, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1903809106112637, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6681898201752106, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4370819588845901, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.386165946673257, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.22096936159219502, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2062134220057723, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3034291347085909, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44733515348468234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7101280163618866, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.41103388155696263, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04585136375429777, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.2410197981998965, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.17540442927778108, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9164317410414902, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5430213346656603, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3783290642450944, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.637135879638444, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0896255992013157, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5531534963222994, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6681898201752106, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.24346167124234563, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6858938488525061, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1162515209757204, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9003613081107777, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.07687818703947563, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0943926553705876, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5649500930551572, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7068480038708743, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3094107327687632, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9257954031055635, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: -2.4210211150643377, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.17540442927778108, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8235697360812901, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8733735183108824, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9723341447192024, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8386300839322514, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.751944056890516, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3182056390060015, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.16672532468868329, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.311219668593953, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8080569079263537, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.808647365916833, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1050688838036706, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3034291347085909, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44733515348468234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6480031154319092, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45743733331017983, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1192265995619928, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5030870314093436, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.21523753695206038, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6023845885348531, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8733735183108824, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2995855699929952, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5534907294852899, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.469568307581626, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.738901627727913, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.0134141130741585, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2508005790245053, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3753673756887268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.051445595169558184, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3899253088064722, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16307804579729174, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44733515348468234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6480031154319092, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45743733331017983, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1192265995619928, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1837837297400361, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3588329145450101, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5689365003841993, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1517593155138361, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1615813214342297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5534907294852899, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0896255992013157, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.738901627727913, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6447625317833174, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3516142976978697, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3753673756887268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1162515209757204, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7549947964673396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.19395247786416348, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.15990456811646792, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6192633029637631, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5924689038465911, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9257954031055635, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: -0.14711870908344032, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7405936505892259, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22831082837064903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8733735183108824, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1615813214342297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5534907294852899, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8242265416882695, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9661996774027496, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6681898201752106, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3516142976978697, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8548570678950715, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1440274032137847, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0486868844228152, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8864185940918176, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7821007533273989, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6480031154319092, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45743733331017983, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0326170590299495, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1837837297400361, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.173146844357048, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5689365003841993, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8733735183108824, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1615813214342297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5534907294852899, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.28821131094486163, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.738901627727913, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3483394784862206, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.24346167124234563, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3616498812417026, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.36252084233200144, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.32783350869563194, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7302370827612066, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9926436290864871, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.239271301062569, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4739855146697503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.13966515615053643, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3094107327687632, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2400019992818672, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: 0.1837837297400361, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.029030940048630716, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22831082837064903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3436229428765334, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1615813214342297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.43646177092908733, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0896255992013157, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1903809106112637, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.808723394865213, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.005908558337672898, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4561063630393989, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.36252084233200144, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9158945300663253, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6937906486694072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4739855146697503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28518489286669996, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.31670515450128167, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1217323148487035, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4927086196106992, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9174504007232576, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8733735183108824, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1615813214342297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5534907294852899, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0896255992013157, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1903809106112637, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3483394784862206, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3516142976978697, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3753673756887268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.36252084233200144, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7549947964673396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07758361940939695, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44733515348468234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5649500930551572, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.015650820081633904, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2400019992818672, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.23657026728620842, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.173146844357048, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22831082837064903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8733735183108824, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1615813214342297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5534907294852899, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.2172397081647652, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1811023396923128, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7643674654692139, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2454487468190156, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5897901519268367, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.577155795517869, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.33075698788352426, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.28809258629386036, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44733515348468234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4834575864933932, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2558272931207739, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.41103388155696263, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04585136375429777, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4720800544256689, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3588329145450101, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.054288380645795886, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3156075302279084, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.11127422948232601, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5534907294852899, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0896255992013157, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7022941333259225, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6447625317833174, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.11910357311316977, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3753673756887268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3072621694873345, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5647465877922476, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8545971255578935, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9926436290864871, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.833450566336932, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7279155239733045, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.10872085773079943, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1747269525763825, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.42324957666101204, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: -1.748033146567435, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5056788800650771, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8235697360812901, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.090804926158682, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9723341447192024, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5534907294852899, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.751944056890516, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.007650941993681, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6681898201752106, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.11910357311316977, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5491821135323276, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5846760999260692, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9234746622592038, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.40777275360230264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4612535611147722, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6548686757535185, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4178056734781035, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.26793916156125386, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7870880267419804, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08772020812646253, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: -2.378453912718159, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4681670432962971, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.14230141656715817, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1361194762893212, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9723341447192024, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.3777556676124396, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9815536125372811, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4979764256563617, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.00270391321063, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16817598404602013, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3753673756887268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1162515209757204, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7549947964673396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3624201387517387, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1228157261894594, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5865512441089105, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5011399118332773, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15260525593031593, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5924689038465911, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9257954031055635, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: -2.2410197981998965, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9117360793808005, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22831082837064903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.9687326304995845, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1615813214342297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.916001048636257, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.751944056890516, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9661996774027496, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8185398855886079, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8378320787418547, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3753673756887268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1162515209757204, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6916664417787927, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7377917841458974, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.839262423662808, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15260525593031593, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8535626361846684, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9257954031055635, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: 0.4397625686427598, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9079618129725997, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.04468788201711646, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3436229428765334, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1615813214342297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8386300839322514, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4582756299184614, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7080035332847491, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.257477498849143, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4370819588845901, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.386165946673257, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.397900263362797, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6916664417787927, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.024903561051647094, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1547848452326797, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1636298560214582, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5802417454628733, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5924689038465911, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8473701538073743, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1640123449382618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2641395782065139, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22831082837064903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2139459533694406, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.17678100075394726, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.447750794073909, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6299069892254753, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5661191904182931, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1245869852675584, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.19358375065758462, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5078866076966775, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.36252084233200144, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9158945300663253, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1768114708240543, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9330508863093614, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5845243643854081, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8968399994875189, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08452637529802441, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8109259056930955, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1837837297400361, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4927086196106992, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22831082837064903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8733735183108824, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1615813214342297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2582463418599152, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5326775913977662, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1259889287164484, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9246816371204367, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.43796448227123175, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3753673756887268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.22096936159219502, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.21958332169915779, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9926436290864871, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6480031154319092, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5924689038465911, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1192265995619928, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: 0.4397625686427598, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3588329145450101, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22831082837064903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.245086915789195, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.13729483310200968, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8386300839322514, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.751944056890516, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1520496217134228, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3483394784862206, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.11910357311316977, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.13789550791843486, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3072621694873345, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9720054301556096, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31960025641105055, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4612535611147722, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6548686757535185, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9940966333698231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8076457447095962, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7870880267419804, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.48344774854781614, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: -0.9015391717683099, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4681670432962971, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.14230141656715817, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.090804926158682, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9723341447192024, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5534907294852899, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9815536125372811, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5697825250502815, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5448774054612601, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3516142976978697, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5540752073593516, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0807394582307144, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9158945300663253, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9325401376114659, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4726858490808074, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8474496988849133, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4739855146697503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1618030784750389, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7141307568918065, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1837837297400361, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4681670432962971, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22831082837064903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8733735183108824, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1615813214342297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.0913170467126247, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8852394818305891, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1259889287164484, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9246816371204367, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3516142976978697, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3753673756887268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1162515209757204, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3022037356693532, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4370622434794955, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4612535611147722, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7679523257094262, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0514429733308543, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5358332301024452, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5542441343944131, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: 0.1837837297400361, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4808186685487559, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8235697360812901, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3436229428765334, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9723341447192024, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7569111771604495, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1772518043536573, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.25450143692024474, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1386881074894832, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4370819588845901, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.386165946673257, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.22096936159219502, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5455621093299523, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1547848452326797, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.068399684720592, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7872955710755883, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5802417454628733, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5924689038465911, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8473701538073743, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1837837297400361, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4681670432962971, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22831082837064903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8733735183108824, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1615813214342297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8386300839322514, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9568467573401196, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1259889287164484, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9246816371204367, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3516142976978697, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9221782363480915, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.36252084233200144, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.32783350869563194, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7381935946033935, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4612535611147722, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.042557807546800275, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4739855146697503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3094107327687632, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.03612695513462394, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: -0.7805759210043235, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.173146844357048, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3744868400901177, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5757162558829405, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1615813214342297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.43646177092908733, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.751944056890516, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1903809106112637, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5330067779675323, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8378320787418547, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3753673756887268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1162515209757204, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1878518986850095, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4815005858301171, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.26678295115109474, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6192633029637631, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15260525593031593, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9634443753723698, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3399544625600813, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: 0.4397625686427598, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.10762874501600095, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.33973060358160345, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3436229428765334, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3065113766056658, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4879014132955757, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0981634256583894, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7080035332847491, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6681898201752106, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0475615143149568, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3753673756887268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.36252084233200144, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7549947964673396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8468646337302941, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4612535611147722, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5635116134859823, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4069723413204371, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.11421099061431317, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8473701538073743, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6029350630597001, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.173146844357048, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22831082837064903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8733735183108824, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1615813214342297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8386300839322514, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9568467573401196, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5661191904182931, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3483394784862206, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7015518091839192, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3753673756887268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6693323122853643, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2823706464758907, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44733515348468234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6192633029637631, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.014911788454307406, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1192265995619928, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: 0.4721455922068738, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.704398559361138, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22831082837064903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1517593155138361, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1615813214342297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5535504690333537, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.805996335718789, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7080035332847491, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6681898201752106, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2508005790245053, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5540752073593516, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.42029136818469626, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9158945300663253, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1694732531341536, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4726858490808074, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8697359750521845, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5722810571397074, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.017603965593015525, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.755940398550139, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1837837297400361, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4570401589141492, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5689365003841993, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8733735183108824, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1615813214342297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.10410043009231312, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0896255992013157, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1259889287164484, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9246816371204367, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4370819588845901, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.386165946673257, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.22096936159219502, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9158945300663253, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4726858490808074, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5649500930551572, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3868102141445001, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04585136375429777, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6740949103784628, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4681670432962971, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22831082837064903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8733735183108824, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3783290642450944, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2582463418599152, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9006369717627343, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2948823027861383, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0083213674262872, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.27534548090200994, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3753673756887268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.05728912099747607, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9155822424026375, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.531820879055937, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44733515348468234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3797366719318251, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1618030784750389, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1192265995619928, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: 0.7526421233543894, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.520959410157267, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.09781816182858039, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0754436113740304, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3708076785336736, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.361338575182256, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4202119568298891, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.515493089728161, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.057333466228005836, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3516142976978697, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5540752073593516, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4222227947610804, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9158945300663253, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0789148623043259, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4726858490808074, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4739855146697503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8386873715208745, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1618030784750389, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.755940398550139, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1837837297400361, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4681670432962971, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22831082837064903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6391204333677207, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.43865235688517723, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0903892567920233, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8852394818305891, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1259889287164484, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9246816371204367, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4370819588845901, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.386165946673257, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3072621694873345, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5071480643670413, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.270558969559948, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.28272641618799077, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6192633029637631, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5924689038465911, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9257954031055635, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: 0.4397625686427598, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2641395782065139, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22831082837064903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2328171246935957, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1615813214342297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8136132971654078, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.28593452063609615, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.16999329966755322, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6681898201752106, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2471603838253758, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.774264928977858, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1162515209757204, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6916664417787927, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9926436290864871, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6367309216111768, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6192633029637631, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19671129782251434, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5924689038465911, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8937626535401243, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: 0.4397625686427598, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7405936505892259, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22831082837064903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3436229428765334, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5515163121139404, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8386300839322514, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.751944056890516, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.024621563052758755, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6681898201752106, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.24346167124234563, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3753673756887268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1162515209757204, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.32783350869563194, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2966287990261385, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9926436290864871, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.239271301062569, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6192633029637631, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7945715539268852, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6517869692896652, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19165429454030036, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: -0.7805759210043235, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4808186685487559, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8235697360812901, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3436229428765334, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9723341447192024, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.43646177092908733, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.751944056890516, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7080035332847491, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7643724195331567, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3516142976978697, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9012661506277353, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.36252084233200144, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7549947964673396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4612535611147722, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6548686757535185, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9940966333698231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.31195228649307216, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6398875373468618, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8473701538073743, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: 0.1837837297400361, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4681670432962971, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22831082837064903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8733735183108824, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.659491093148717, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5534907294852899, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0896255992013157, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1259889287164484, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.240456546623412, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4370819588845901, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3753673756887268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.13017173353446454, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.009118403073882897, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2569127252312482, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2579940721616869, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.029620053401712837, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5673877367107827, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7177119141539055, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.755940398550139, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1837837297400361, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.520959410157267, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5505889567994608, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8733735183108824, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1615813214342297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.810857692585935, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8852394818305891, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.305729935235924, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.057333466228005836, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2454487468190156, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.07928372496319222, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5846760999260692, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7549947964673396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4612535611147722, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6548686757535185, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5197032898507392, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13644023206672, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7870880267419804, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08772020812646253, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: -2.2410197981998965, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4681670432962971, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22071580611351238, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.090804926158682, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5030148310874538, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8045420413666691, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.20331959567642233, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.167788724027587, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1364266700422618, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2508005790245053, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3753673756887268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.22096936159219502, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9158945300663253, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3034291347085909, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09814287740799948, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6480031154319092, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45743733331017983, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1192265995619928, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.10395899718845997, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3588329145450101, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5689365003841993, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8733735183108824, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1615813214342297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.319171872156267, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0896255992013157, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.738901627727913, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6447625317833174, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3516142976978697, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4561063630393989, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3072621694873345, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4421870773808616, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4612535611147722, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4739855146697503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.20099183481527383, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0705966044355747, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4845250374712258, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: 0.1837837297400361, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4681670432962971, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.14230141656715817, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8733735183108824, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1615813214342297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5534907294852899, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0896255992013157, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1259889287164484, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0504059087781483, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8378320787418547, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3753673756887268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.36252084233200144, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6916664417787927, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7760628287397384, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.45560748586945804, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9958928871476671, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6651066540661974, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08452637529802441, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7927396297376734, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: 1.5387905274279303, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5838174706172636, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2814073389934341, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3436229428765334, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.03747296404104976, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8386300839322514, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.5527092642193754, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1811023396923128, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7643674654692139, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2454487468190156, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.23786236390750193, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5846760999260692, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1709825179664588, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.40777275360230264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9503519517886367, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5492203222365002, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6192633029637631, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2558272931207739, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.41103388155696263, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9257954031055635, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1837837297400361, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.17540442927778108, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.06235525608582329, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1055225292103172, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.37823840182378915, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6181433610323175, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0896255992013157, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1659708219697524, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.4934428188804434, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2454487468190156, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.386165946673257, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0019642743055819922, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2062134220057723, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.40777275360230264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9503519517886367, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.43258667262615946, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5649500930551572, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2558272931207739, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.41103388155696263, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04585136375429777, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.2410197981998965, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.17540442927778108, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22071580611351238, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9311830633072895, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3783290642450944, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.3777556676124396, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.1230039134599283, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1659708219697524, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8957459732057473, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.11910357311316977, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.386165946673257, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3072621694873345, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6916664417787927, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8240391369707702, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1547848452326797, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9940966333698231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5802417454628733, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7870880267419804, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2979497491207599, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: 1.2243283055739622, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4681670432962971, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.14230141656715817, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3769225800805043, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9723341447192024, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.35391119797863013, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9568467573401196, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5661191904182931, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1245869852675584, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.24346167124234563, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.267100622604225, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.22096936159219502, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9268496150492156, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18338670299332482, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.145679735523124, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.239271301062569, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6192633029637631, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7068480038708743, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3094107327687632, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1192265995619928, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: -1.4659625578064643, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4808186685487559, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8235697360812901, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1517593155138361, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1615813214342297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.43646177092908733, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0896255992013157, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7080035332847491, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3483394784862206, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8549440557170289, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4561063630393989, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.36252084233200144, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7944071050614382, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.36278197327649614, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1784316206838344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.288879760318311, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4739855146697503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1611206411903654, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0705966044355747, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2400019992818672, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1837837297400361, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1581444549705838, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22831082837064903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8733735183108824, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1615813214342297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3419925308003804, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0896255992013157, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1903809106112637, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.124030937499033, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24944537146088352, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3753673756887268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5597996339785157, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.4657809528183017, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8146536383875351, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.029620053401712837, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6480031154319092, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.41103388155696263, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4287272992894489, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: 0.4721455922068738, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3588329145450101, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5505889567994608, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2952657839407837, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.49706569768201003, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8386300839322514, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6891138515368127, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5353312535725983, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6214952663618714, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3516142976978697, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3753673756887268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.36252084233200144, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4461654459535183, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1228157261894594, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9237680371565133, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.25737379759716583, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7446510308049699, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: 0.1837837297400361, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2056327315358689, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22831082837064903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.305785298695333, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1615813214342297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1727625474330241, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0896255992013157, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9661996774027496, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3483394784862206, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.19358375065758462, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4561063630393989, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.36252084233200144, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.27406537157099414, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4612535611147722, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9958928871476671, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5649500930551572, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1042011382986447, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.345987819980557, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1455846608027154, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1837837297400361, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.173146844357048, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22831082837064903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8733735183108824, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1615813214342297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.07268051966039463, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.2172397081647652, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.6053212334303266, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3527462342533765, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.06122273406519238, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1429612417062862, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1162515209757204, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9158945300663253, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7302370827612066, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44733515348468234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.239271301062569, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6480031154319092, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7068480038708743, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45743733331017983, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1192265995619928, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: 0.1837837297400361, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4808186685487559, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8235697360812901, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5627930843013425, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9723341447192024, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5534907294852899, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7942107054075247, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.038236725438652, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6681898201752106, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.24346167124234563, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3753673756887268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6105067614995661, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3022037356693532, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.027369194345800762, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1547848452326797, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.656406576647882, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6192633029637631, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.475183522216003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5358332301024452, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9993467564826857, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: -2.239647273151878, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2641395782065139, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.17209617623795653, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3769225800805043, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1615813214342297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8386300839322514, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.751944056890516, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7080035332847491, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5394431221999144, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4370819588845901, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.23786236390750193, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0019642743055819922, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2062134220057723, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.40777275360230264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9503519517886367, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0027242019161409, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5649500930551572, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.41103388155696263, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4792241932630893, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.2410197981998965, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.17540442927778108, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9164317410414902, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1620409351275631, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.11127422948232601, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.3777556676124396, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.053368815468071595, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3182056390060015, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8957459732057473, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.05919581094898524, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3753673756887268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1162515209757204, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3022037356693532, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7486950706947859, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7679523257094262, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9318570802927139, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.475183522216003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5358332301024452, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5542441343944131, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.07423387471064945, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.42489772316858165, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6465842414188825, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8733735183108824, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.202692593860425, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5534907294852899, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.751944056890516, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9661996774027496, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4974200631255836, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.29794937489746787, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5540752073593516, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.22096936159219502, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7428925643646762, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7302370827612066, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8472220717312867, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9599020924381718, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3914426492874705, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7068480038708743, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3094107327687632, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9589865720651343, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: -0.7805759210043235, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4808186685487559, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8235697360812901, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3436229428765334, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1615813214342297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.43646177092908733, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1745273320811236, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8553608544211689, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9246816371204367, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.24346167124234563, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9904938359234765, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1162515209757204, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6916664417787927, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9926436290864871, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7679523257094262, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6026900619888593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.475183522216003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5358332301024452, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9257954031055635, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4397625686427598, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2498164782231468, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8235697360812901, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.8925634047383775, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.040185636232240224, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.524807933092868, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.751944056890516, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7080035332847491, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4974200631255836, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.24346167124234563, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9574365342226683, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1162515209757204, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7549947964673396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.22470020637995392, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9926436290864871, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7679523257094262, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4069723413204371, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.475183522216003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5358332301024452, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5542441343944131, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: 0.1837837297400361, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.42736939904623716, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.49703895058914166, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8733735183108824, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1615813214342297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.43646177092908733, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0896255992013157, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7080035332847491, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4974200631255836, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.43796448227123175, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3753673756887268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.22096936159219502, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2418727970711512, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1114120988876397, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44733515348468234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6480031154319092, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1618030784750389, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4810953908116815, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: 0.4721455922068738, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4681670432962971, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22831082837064903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3436229428765334, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1615813214342297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5535504690333537, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0896255992013157, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.15664835933891652, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6681898201752106, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8378320787418547, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3753673756887268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1162515209757204, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6916664417787927, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9926436290864871, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7679523257094262, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6192633029637631, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15260525593031593, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5924689038465911, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5542441343944131, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: -1.854211367831771, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4808186685487559, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0589624943272158, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3436229428765334, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.616479848310717, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.31290913064213516, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.751944056890516, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7080035332847491, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4974200631255836, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2454487468190156, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7351790590723052, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6154116246814685, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1709825179664588, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.218953461006941, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0027242019161409, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4834575864933932, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.41103388155696263, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8473701538073743, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.368762942903644, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.3034378406693086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.20755575072207083, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1585151744646458, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.415851640675332, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0712423430386293, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7960878909474942, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9661996774027496, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8957459732057473, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4370819588845901, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.386165946673257, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.30351410924064, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1649806054520664, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2402647004807181, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0210332888476505, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0701118603530664, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5802417454628733, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.41103388155696263, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8473701538073743, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: 0.4397625686427598, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.520959410157267, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22831082837064903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.305785298695333, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1615813214342297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8386300839322514, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.30319412909165055, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.305729935235924, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.10008699844924551, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2454487468190156, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.23786236390750193, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1667413360320231, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6916664417787927, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.12986390868065828, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0315650903201543, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0027242019161409, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1517550802392966, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24887888745137787, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.41103388155696263, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04585136375429777, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4397625686427598, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2641395782065139, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22071580611351238, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3156075302279084, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1615813214342297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.3777556676124396, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8048458846344753, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1659708219697524, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.48731752403586603, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.43796448227123175, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3753673756887268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.36252084233200144, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7549947964673396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5828719334787339, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44733515348468234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4069723413204371, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1618030784750389, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8473701538073743, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4721455922068738, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3588329145450101, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22831082837064903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6434708686144863, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1615813214342297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5535504690333537, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0896255992013157, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.515493089728161, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1697787179628172, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.24346167124234563, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.386165946673257, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.22797698505983827, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2062134220057723, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.01734243906758537, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1723043468234002, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3110295066755915, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5649500930551572, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3766258629668471, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.14679210501021311, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0592665559669556, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.5144769159024327, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3982769127048923, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9164317410414902, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3436229428765334, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1877084664094129, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3041373332395598, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0896255992013157, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7080035332847491, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6681898201752106, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.24346167124234563, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7429133655214983, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1162515209757204, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.32783350869563194, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7302370827612066, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44733515348468234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6480031154319092, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7068480038708743, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3094107327687632, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5071445024350596, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1837837297400361, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.40121379231500254, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8235697360812901, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8733735183108824, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1615813214342297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.43646177092908733, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.751944056890516, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5224650522684797, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6447625317833174, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6617134369710154, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.386165946673257, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0019642743055819922, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2062134220057723, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7813843728563523, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3379829855140084, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8340345239052226, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.41103388155696263, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.29428673995082877, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.2410197981998965, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.17540442927778108, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9164317410414902, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8733735183108824, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3783290642450944, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8386300839322514, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9006369717627343, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5339946389531587, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6681898201752106, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4370819588845901, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8551456603853896, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3072621694873345, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6916664417787927, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5037807656461293, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7648967313711246, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0484778625467635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.851931661035904, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5802417454628733, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5924689038465911, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8473701538073743, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4397625686427598, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2641395782065139, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22831082837064903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9853463672631648, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09508414901946816, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8386300839322514, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8138829136040715, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6354782268240866, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1245869852675584, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5206048169268923, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3753673756887268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5597996339785157, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8260700421290692, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8146536383875351, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.029620053401712837, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7376974353860204, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.41103388155696263, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8473701538073743, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.9697727623333436, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9117360793808005, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9935291574443943, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.305785298695333, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3708076785336736, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7408957758113381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5910075714967487, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.305729935235924, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5377384428072243, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2454487468190156, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.23786236390750193, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.377772757777854, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1709825179664588, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7302370827612066, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9503519517886367, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0027242019161409, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0818677158323333, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2558272931207739, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6446624696970836, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.33750142290208984, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7805759210043235, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.638890055921508, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22071580611351238, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3436229428765334, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2442540278514507, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.3777556676124396, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.083066072137873, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7080035332847491, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9634230103656649, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4370819588845901, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.733678508423352, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5597996339785157, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7549947964673396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.36674246222146856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3797366719318251, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.41103388155696263, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6424346474048028, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: -1.3842326449816804, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3488829146034047, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22831082837064903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1749231257148829, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3708076785336736, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5534907294852899, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.07316860899378125, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.305729935235924, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.057333466228005836, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8378320787418547, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3753673756887268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1162515209757204, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4861011432568356, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9926436290864871, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9969292406586695, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6192633029637631, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15260525593031593, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11132411235534667, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9257954031055635, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: 0.8736061956364497, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.436792840529297, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9639748771124199, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3436229428765334, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1615813214342297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8386300839322514, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.0005297646311700488, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8269916491027854, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6681898201752106, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2126544264249235, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3753673756887268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5448230937189578, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6916664417787927, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7923902446420235, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9926436290864871, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.928289577029323, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15260525593031593, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5924689038465911, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9257954031055635, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: 0.4397625686427598, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7405936505892259, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22831082837064903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1825016972006188, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.29563772015788925, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8386300839322514, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.751944056890516, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7080035332847491, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3630686995669403, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3516142976978697, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8259147725777329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.22096936159219502, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4781313239788714, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1114120988876397, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9926436290864871, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4739855146697503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.48402212506463155, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.176938126293309, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1837837297400361, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6589872302810564, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.34789520149427844, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3436229428765334, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1615813214342297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2582463418599152, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8852394818305891, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1259889287164484, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6681898201752106, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2508005790245053, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3753673756887268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.22096936159219502, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9158945300663253, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6050985262917747, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4726858490808074, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8950449320990981, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1460346598871477, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8364287841401821, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.669936192654984, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4681670432962971, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22831082837064903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8733735183108824, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.24166527051413556, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.07294073001486232, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8852394818305891, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.738901627727913, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.329324454683117, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2508005790245053, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3753673756887268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.22096936159219502, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9835293405405603, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3034291347085909, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9255854251635485, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6192633029637631, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15260525593031593, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45743733331017983, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1192265995619928, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: 0.1837837297400361, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3588329145450101, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5689365003841993, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8733735183108824, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1615813214342297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8386300839322514, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1152876825467115, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7080035332847491, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.8301715608027425, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.11910357311316977, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0462569079114576, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.12588421131511657, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7549947964673396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.824346450248105, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5624199878498505, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6548686757535185, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7376974353860204, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.41103388155696263, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.43055387615287277, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: -2.2410197981998965, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4681670432962971, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3439975134589641, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.305785298695333, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9723341447192024, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6254789610580298, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5910075714967487, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1259889287164484, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.207302480391727, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9651106755803129, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.16894376784181997, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.23628615536568243, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5664024873441501, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2922055946267189, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9926436290864871, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7679523257094262, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0887264807353445, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3189613564342906, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4612313239333599, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5542441343944131, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: -1.9014828902671523, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4808186685487559, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4470505705268515, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3436229428765334, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9723341447192024, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7300577035095468, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9843176733400882, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.531671212243762, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4974200631255836, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.24346167124234563, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3753673756887268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.40158562864965697, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5975705815801686, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1114120988876397, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14214254874067955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7679523257094262, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7052090144883544, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6200140675256964, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.14679210501021311, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9257954031055635, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: 0.1837837297400361, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.09882125651478857, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8235697360812901, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3436229428765334, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8961163542378154, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8351930653290744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0068787986551642, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2777238604557928, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4974200631255836, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.24346167124234563, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4561063630393989, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.22096936159219502, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0372441812631799, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08724135031563351, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5961894144237827, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2114657887223745, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6192633029637631, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1125836702382028, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.782558466359814, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7265478456768709, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1837837297400361, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.364732518416798, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22831082837064903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3436229428765334, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1615813214342297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3041373332395598, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0896255992013157, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7080035332847491, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9246816371204367, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.006905906640881032, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5540752073593516, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.22096936159219502, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9158945300663253, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4726858490808074, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4739855146697503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1618030784750389, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.755940398550139, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09008476138152079, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9587355475146087, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22831082837064903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8733735183108824, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1615813214342297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2582463418599152, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8852394818305891, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1259889287164484, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5723366338657938, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16594547944588367, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3753673756887268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1162515209757204, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2934833736884956, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3034291347085909, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7954547159864973, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6480031154319092, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4571386936160187, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5924689038465911, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1529117447216086, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: 0.4397625686427598, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3588329145450101, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22831082837064903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5246043580213522, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2302085102352578, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5534907294852899, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8869407525704689, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7080035332847491, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6447625317833174, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8784563291902374, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3753673756887268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1162515209757204, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.32783350869563194, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7302370827612066, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9926436290864871, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.239271301062569, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2432846607248926, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7068480038708743, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8621902581251233, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.49398436052416345, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: -0.7805759210043235, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4808186685487559, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8235697360812901, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3436229428765334, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9723341447192024, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8391736093746109, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.751944056890516, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7080035332847491, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6681898201752106, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2454487468190156, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.23786236390750193, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5846760999260692, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1709825179664588, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.40777275360230264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9503519517886367, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9779957783328315, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.016324663936405, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2558272931207739, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.050671266156137, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6047451756045114, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.0824652929240224, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.17540442927778108, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3967355164731913, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3156075302279084, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.11127422948232601, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.3777556676124396, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0830847432958863, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1659708219697524, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.764186895909233, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2925607329063339, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3753673756887268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5597996339785157, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.047898546291237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8146536383875351, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1268159936956599, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3797366719318251, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4124632246482505, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6213157097315334, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4287272992894489, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: 0.6794950030575649, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.173146844357048, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5505889567994608, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.305785298695333, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3708076785336736, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8386300839322514, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0896255992013157, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.16745874705399055, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3483394784862206, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9286599364311467, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9156877215704744, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.22096936159219502, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9158945300663253, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.13031823984827673, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44733515348468234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6480031154319092, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2559590507824857, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45743733331017983, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1192265995619928, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8778396819734234, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3588329145450101, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5689365003841993, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8733735183108824, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1615813214342297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.12094904873352019, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0896255992013157, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.738901627727913, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1741340282178703, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35197806221692973, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3753673756887268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.12588421131511657, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2488339354190512, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5332586806488022, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3359813274273251, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.637564178408183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7376974353860204, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.43104703238053643, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6850802922232102, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7756593484329859, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9117360793808005, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22831082837064903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.13022902049404173, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3708076785336736, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8386300839322514, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.1426045871592803, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1811023396923128, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7643674654692139, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8153385941964104, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.23786236390750193, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.36252084233200144, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9158945300663253, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.40777275360230264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44733515348468234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4290228581815023, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5649500930551572, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2558272931207739, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08452637529802441, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8473701538073743, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.2410197981998965, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4927086196106992, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22071580611351238, enabled: false}
      - {innovation: 14, source: 4, target: 7, weight: 1.3156075302279084, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1615813214342297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.3777556676124396, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.2172397081647652, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1659708219697524, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8957459732057473, enabled: true}
      - {innovation: 24, source: 3, target: 11, weight: 1, enabled: true}
      - {innovation: 25, source: 11, target: 7, weight: 0.22071580611351238, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2508005790245053, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.714850612684989, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0534238336465467, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.37784722976438845, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9926436290864871, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6192633029637631, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.34522412777199046, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7743822824051878, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1192265995619928, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: 0.4397625686427598, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.07311250969101768, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5689365003841993, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8733735183108824, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1615813214342297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8922994607192413, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9898593944200217, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5783546352629763, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6681898201752106, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.24346167124234563, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3753673756887268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1162515209757204, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.32783350869563194, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7302370827612066, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9926436290864871, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.239271301062569, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6192633029637631, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7068480038708743, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2634211997608783, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9257954031055635, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: -0.7805759210043235, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4808186685487559, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8235697360812901, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3436229428765334, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9723341447192024, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1551786351760569, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.751944056890516, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.33817673590597946, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6681898201752106, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4370819588845901, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3753673756887268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24301746163424023, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8196343996200346, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3034291347085909, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44733515348468234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6480031154319092, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17914523174858654, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1192265995619928, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1837837297400361, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3588329145450101, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7616052646267372, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8733735183108824, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5459101479215818, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5534907294852899, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3112629922873897, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3157516908201205, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6681898201752106, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4370819588845901, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3753673756887268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.36252084233200144, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2228497732333627, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3833045735106935, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5649500930551572, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.31049431330873956, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04585136375429777, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5679265810672041, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.173146844357048, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.08930987656658451, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8733735183108824, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1615813214342297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5534907294852899, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.680361087902245, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.743893166808118, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.08126203291239675, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2609339894334298, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4561063630393989, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35023521897280196, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7456733886325394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1114120988876397, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9926436290864871, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6548686757535185, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.121060275987746, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.06781153591529332, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.11152468244264213, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.13697648219153807, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4681670432962971, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8908286917475188, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.090804926158682, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1877084664094129, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3041373332395598, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0896255992013157, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7080035332847491, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.769668357807469, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.24346167124234563, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4561063630393989, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9466219928139545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9960629998026973, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1114120988876397, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9926436290864871, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2114657887223745, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6192633029637631, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5886925541206944, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.35242576048158, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9257954031055635, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: 0.1837837297400361, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4681670432962971, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22831082837064903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3436229428765334, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1877084664094129, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1817653008743938, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0896255992013157, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7080035332847491, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6681898201752106, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3156616172447119, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6892690966678547, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5083872206084327, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9158945300663253, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1114120988876397, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9926436290864871, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2114657887223745, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.07969075932664, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06980547502629253, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.14679210501021311, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9257954031055635, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.0356392270588555, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3588329145450101, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22831082837064903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8733735183108824, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1877084664094129, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3041373332395598, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0896255992013157, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7080035332847491, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6681898201752106, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.19358375065758462, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3753673756887268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.36252084233200144, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.158522652684018, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9849159574336849, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9958928871476671, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5649500930551572, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08452637529802441, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9328510802587867, enabled: false}
      - {innovation: 11, source: 1, target: 7, weight: 0.7756593484329859, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4927086196106992, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22831082837064903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0453783473547178, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1615813214342297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4442553657978083, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.779171577137987, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1811023396923128, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.207302480391727, enabled: true}
species:
  - id: 0
    best_fitness: 1.9770175440224018
    last_improved: 7
    created: 0
    members: [9900, 9901, 9902, 9903, 9905, 9906, 9907, 9908, 9909, 9911, 9912, 9913, 9914, 9915, 9916, 9917, 9918, 9921, 9922, 9923, 9924, 9925, 9927, 9928, 9929, 9930, 9931, 9932, 9933, 9934, 9935, 9936, 9937, 9938, 9941, 9942, 9944, 9945, 9946, 9947, 9948, 9949, 9950, 9951, 9952, 9953, 9954, 9956, 9958, 9961, 9962, 9963, 9965, 9966, 9967, 9968, 9969, 9970, 9971, 9972, 9973, 9974, 9976, 9977, 9978, 9979, 9980, 9982, 9983, 9984, 9985, 9988, 9989, 9991, 9992, 9994, 9995, 9997, 9998, 9999]
    representative:
      id: 9871
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.9518560878944056, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.3753673756887268, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.36252084233200144, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.2062134220057723, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.12382769610382421, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.4069723413204371, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.1295080884427955, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.1618030784750389, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.8473701538073743, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.45143457912096774, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.173146844357048, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.28515076096898784, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.8128269446641057, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.39065091211051023, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.5534907294852899, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.0896255992013157, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.9661996774027496, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.6169061247279672, enabled: true}
  - id: 195
    best_fitness: 2.1088553978222193e-244
    last_improved: 98
    created: 95
    members: [9904, 9919, 9926, 9940, 9943, 9959, 9986, 9993]
    representative:
      id: 9810
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.07180998207818126, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.0609950375282915, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.959155351945471, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.5975705815801686, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.59855933027204, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.3802547928443214, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.2114657887223745, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.6192633029637631, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.6983887011472025, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.4128284830406681, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.8077446559420368, enabled: false}
        - {innovation: 11, source: 1, target: 7, weight: -1.0420710884414912, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.4808186685487559, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.4451155294195163, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.0590256521757608, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.784803825797834, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.3034999551800543, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.751944056890516, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.305729935235924, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.1245869852675584, enabled: true}
  - id: 197
    best_fitness: 0
    last_improved: 96
    created: 96
    members: [9960, 9981, 9996]
    representative:
      id: 9823
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.9090841707580046, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.3753673756887268, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.3072621694873345, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.7549947964673396, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.6200525184842234, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.0746964466880984, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.8421939115347614, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.560983605612235, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.2363227232196521, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.41103388155696263, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.8473701538073743, enabled: false}
        - {innovation: 11, source: 1, target: 7, weight: -0.9923142105231932, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.4808186685487559, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.8115939503450527, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.305785298695333, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.9723341447192024, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.21918387638314663, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -3.360888787458334, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.9661996774027496, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.6681898201752106, enabled: true}
  - id: 201
    best_fitness: 0
    last_improved: 97
    created: 97
    members: [9939, 9975, 9990]
    representative:
      id: 9878
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.24346167124234563, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.3753673756887268, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.699899910517868, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.5201696179067072, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.5735690065212461, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.7587436975405573, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.12205003663518355, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.16419855214212153, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.07343336142251941, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.04585136375429777, enabled: false}
        - {innovation: 11, source: 1, target: 7, weight: -0.21284889583709488, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 2.249870347576172, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.8235697360812901, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.9737368564450809, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.9723341447192024, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.095437289162663, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.9481220432879087, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.7080035332847491, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.569701921991309, enabled: true}
  - id: 203
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9910, 9957]
    representative:
      id: 9910
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.24346167124234563, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.6858938488525061, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.1162515209757204, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.9003613081107777, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.07687818703947563, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.0943926553705876, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.5649500930551572, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.7068480038708743, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.3094107327687632, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.9257954031055635, enabled: false}
        - {innovation: 11, source: 1, target: 7, weight: -2.4210211150643377, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.17540442927778108, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.8235697360812901, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.8733735183108824, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.9723341447192024, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.8386300839322514, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.751944056890516, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.3182056390060015, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.16672532468868329, enabled: true}
  - id: 204
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9920, 9987]
    representative:
      id: 9920
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.11910357311316977, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.5491821135323276, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.5846760999260692, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.9234746622592038, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.40777275360230264, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.4612535611147722, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.6548686757535185, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.4178056734781035, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.26793916156125386, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.7870880267419804, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.08772020812646253, enabled: false}
        - {innovation: 11, source: 1, target: 7, weight: -2.378453912718159, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.4681670432962971, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.14230141656715817, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.1361194762893212, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.9723341447192024, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.3777556676124396, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.9815536125372811, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.4979764256563617, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.00270391321063, enabled: true}
  - id: 205
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9955]
    representative:
      id: 9955
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.06122273406519238, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.1429612417062862, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.1162515209757204, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.9158945300663253, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.7302370827612066, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.44733515348468234, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.239271301062569, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.6480031154319092, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.7068480038708743, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.45743733331017983, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.1192265995619928, enabled: false}
        - {innovation: 11, source: 1, target: 7, weight: 0.1837837297400361, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.4808186685487559, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.8235697360812901, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.5627930843013425, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.9723341447192024, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.5534907294852899, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.7942107054075247, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.038236725438652, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.6681898201752106, enabled: true}
  - id: 206
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9964]
    representative:
      id: 9964
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.2454487468190156, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.7351790590723052, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.6154116246814685, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.1709825179664588, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.218953461006941, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.0027242019161409, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.4834575864933932, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.41103388155696263, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.8473701538073743, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -2.368762942903644, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 2.3034378406693086, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.20755575072207083, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.1585151744646458, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.415851640675332, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.0712423430386293, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.7960878909474942, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.9661996774027496, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.8957459732057473, enabled: true}
champion:
  fitness: 1.9770175440224018
  generation: 7
  genome:
    id: 709
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3516142976978697, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3753673756887268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.36252084233200144, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7549947964673396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4612535611147722, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4069723413204371, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1618030784750389, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8473701538073743, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1837837297400361, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.173146844357048, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22831082837064903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8733735183108824, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1615813214342297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5534907294852899, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0896255992013157, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9661996774027496, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3483394784862206, enabled: true}
history:
  - [0, 1.2556157205792473e-118, 1.2556157205792472e-120, 1.2493218678099268e-119, 0, 52, 4, 6, 20, 0]
  - [1, 3.47921205456171e-52, 3.47921205456171e-54, 3.4617722853188154e-53, 0, 153, 6, 6, 20, 0]
  - [2, 3.47921205456171e-52, 3.47921205456171e-54, 3.4617722853188177e-53, 0, 217, 7, 6, 20.01, 0.01]
  - [3, 3.47921205456171e-52, 3.47921205456171e-54, 3.4617722853188177e-53, 0, 315, 6, 6, 20, 0]
  - [4, 3.47921205456171e-52, 3.47921205456171e-54, 3.461772285318818e-53, 0, 400, 5, 6, 20, 0]
  - [5, 8.653462566533039e-05, 8.653462566533039e-07, 8.610086541172773e-06, 0, 518, 8, 6, 20, 0]
  - [6, 8.653462566533039e-05, 8.653462566533039e-07, 8.610086541172771e-06, 0, 600, 6, 6, 20, 0]
  - [7, 1.9770175440224018, 0.019771040786480672, 0.19671067514201007, 0, 709, 2, 6, 20, 0]
  - [8, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 800, 3, 6, 20, 0]
  - [9, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 900, 4, 6, 20, 0]
  - [10, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 1000, 6, 6, 20, 0]
  - [11, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 1100, 1, 6, 20, 0]
  - [12, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 1200, 5, 6, 20, 0]
  - [13, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 1300, 3, 6, 20, 0]
  - [14, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 1400, 3, 6, 20, 0]
  - [15, 1.9770175440224018, 0.019776427590601497, 0.19671014339483317, 0, 1500, 5, 6, 20, 0]
  - [16, 1.9770175440224018, 0.019770176148218434, 0.1967107618530114, 0, 1600, 4, 6, 20, 0]
  - [17, 1.9770175440224018, 0.019770175440224066, 0.19671076192416703, 0, 1700, 7, 6, 20, 0]
  - [18, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 1800, 1, 6, 20, 0]
  - [19, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 1900, 3, 6, 20, 0]
  - [20, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 2000, 6, 6, 20, 0]
  - [21, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 2100, 7, 6, 20, 0]
  - [22, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 2200, 3, 6, 20, 0]
  - [23, 1.9770175440224018, 0.019770176995095524, 0.19671076176789715, 0, 2300, 7, 6, 20, 0]
  - [24, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 2400, 6, 6, 20, 0]
  - [25, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 2500, 6, 6, 20, 0]
  - [26, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 2600, 6, 6, 20, 0]
  - [27, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 2700, 5, 6, 20, 0]
  - [28, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 2800, 1, 6, 20, 0]
  - [29, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 2900, 6, 6, 20, 0]
  - [30, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 3000, 9, 6, 20, 0]
  - [31, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 3100, 5, 6, 20, 0]
  - [32, 1.9770175440224018, 0.019807767882090113, 0.19670733932525586, 0, 3200, 2, 6, 20, 0]
  - [33, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 3300, 2, 6, 20, 0]
  - [34, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 3400, 5, 6, 20, 0]
  - [35, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 3500, 10, 6, 20.01, 0.01]
  - [36, 1.9770175440224018, 0.039540350880448036, 0.27678245616313657, 0, 3600, 4, 6, 20, 0]
  - [37, 1.9770175440224018, 0.019835799728342433, 0.1967052500508818, 0, 3700, 6, 6, 20, 0]
  - [38, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 3800, 4, 6, 20, 0]
  - [39, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 3900, 3, 6, 20, 0]
  - [40, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 4000, 5, 6, 20, 0]
  - [41, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 4100, 9, 6, 20, 0]
  - [42, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 4200, 6, 6, 20, 0]
  - [43, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 4300, 8, 6, 20, 0]
  - [44, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 4400, 11, 6, 20, 0]
  - [45, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 4500, 7, 6, 20, 0]
  - [46, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 4600, 9, 6, 20, 0]
  - [47, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 4700, 12, 6, 20, 0]
  - [48, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 4800, 7, 6, 20, 0]
  - [49, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 4900, 6, 6, 20, 0]
  - [50, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 5000, 6, 6, 20, 0]
  - [51, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 5100, 7, 6, 20, 0]
  - [52, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 5200, 7, 6, 20, 0]
  - [53, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 5300, 4, 6, 20, 0]
  - [54, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 5400, 8, 6, 20, 0]
  - [55, 1.9770175440224018, 0.0197701754405902, 0.19671076192413067, 0, 5500, 1, 6, 20, 0]
  - [56, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 5600, 3, 6, 20, 0]
  - [57, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 5700, 8, 6, 20, 0]
  - [58, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 5800, 9, 6, 20, 0]
  - [59, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 5900, 5, 6, 20, 0]
  - [60, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 6000, 7, 6, 20, 0]
  - [61, 1.9770175440224018, 0.019770175440224063, 0.19671076192416703, 0, 6100, 5, 6, 20, 0]
  - [62, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 6200, 6, 6, 20, 0]
  - [63, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 6300, 5, 6, 20, 0]
  - [64, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 6400, 4, 6, 20, 0]
  - [65, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 6500, 6, 6, 20, 0]
  - [66, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 6600, 8, 6, 20.01, 0.01]
  - [67, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 6700, 4, 6, 20, 0]
  - [68, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 6800, 5, 6, 20, 0]
  - [69, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 6900, 9, 6, 20, 0]
  - [70, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 7000, 4, 6, 20, 0]
  - [71, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 7100, 7, 6, 20, 0]
  - [72, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 7200, 9, 6, 20, 0]
  - [73, 1.9770175440224018, 0.019770175440224177, 0.196710761924167, 0, 7300, 6, 6, 20, 0]
  - [74, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 7400, 2, 6, 20, 0]
  - [75, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 7500, 5, 6, 20, 0]
  - [76, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 7600, 7, 6, 20, 0]
  - [77, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 7700, 8, 6, 20.01, 0.01]
  - [78, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 7800, 4, 6, 20.02, 0.04]
  - [79, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 7900, 8, 6, 19.84, 0.01]
  - [80, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 8000, 5, 6, 19.88, 0]
  - [81, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 8100, 5, 6, 19.56, 0]
  - [82, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 8200, 6, 6, 19.57, 0]
  - [83, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 8300, 5, 6, 19.48, 0]
  - [84, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 8400, 8, 6, 19.45, 0]
  - [85, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 8500, 1, 6, 19.51, 0]
  - [86, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 8600, 2, 6, 19.33, 0]
  - [87, 1.9770175440224018, 0.019770175441246166, 0.19671076192406428, 0, 8700, 4, 6, 19.26, 0]
  - [88, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 8800, 5, 6, 19.36, 0]
  - [89, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 8900, 7, 6, 19.44, 0]
  - [90, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 9000, 6, 6, 19.4, 0]
  - [91, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 9100, 9, 6, 19.26, 0]
  - [92, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 9200, 7, 6, 19.36, 0]
  - [93, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 9300, 7, 6, 19.33, 0.01]
  - [94, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 9400, 6, 6, 19.34, 0]
  - [95, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 9500, 3, 6, 19.34, 0]
  - [96, 1.9770175440224018, 0.01995828171559222, 0.196700760247052, 0, 9600, 8, 6, 19.32, 0]
  - [97, 1.9770175440224018, 0.01977017544411859, 0.19671076192377587, 0, 9700, 9, 6, 19.6, 0]
  - [98, 1.9770175440224018, 0.019770175440224018, 0.19671076192416703, 0, 9800, 6, 6, 19.61, 0]
# checksum fnv1a64 a501497f09ebeb43
