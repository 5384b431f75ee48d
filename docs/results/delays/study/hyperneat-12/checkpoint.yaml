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

rng: 18042535255927052698 874250533488771708 3908139863398820929 8434078029982912480 13936042054748940188 4282953778661171431 8266220138491209586 16428462883129335695 10077358511415953082 17433397345080831432 9618030127362370943 13517971040157076325 18438222259532071081 6413664704606145695 7411465120358948581 6167140237158220501 2766927401800537039 14899926792894377449 2243597889013618982 1969073842018840581 6333147092902338183 11645948016214458270 2454793880379026473 2955665818651344126 8605244107088870516 6372647538509565779 12491950528066598561 11706015262507497989 5086938158142035251 17729772041233499739 4226416164736271913 3808557288098835561 2210059266931183641 15371051219001264850 15508724610559722491 13722323712405211366 11699244489746009369 143951832476071509 3054109795398477686 16324392014318871258 14473949318741935186 10547697346970869423 17313073307812077973 7178273605678781175 11794180203600117517 17536076352623786986 10377990483993752427 6413725456809896948 3808307077383352208 11747923203894921960 3623382682759957349 1149139238671582289 8437923643597474163 4985901879641403936 2694791788401634230 17171301628874061410 16052161692924298772 16765559834201983277 18102313633380179602 9248593790780244364 2096293287214685569 8449834938526705238 4823042404544323858 5963698442317746847 17088381641915217769 4913417976670137035 12007582756449123994 3353321398601231617 1228554684673148617 7740978973214768330 11469756197830027451 13991474797534822515 6189678154267614669 2709083492128624370 16488930203050286660 9212451307067307362 17920844274338862897 9240191549247519409 18019994373045314760 15106115361061326334 7305580666272688239 1762417340674298321 4602590673250217081 10459777607147256490 2992971382399065846 9407427021658715690 7982217762955610001 7876600069428539971 13879055001275649907 1299295724808577294 7625142702284030969 16308954288693297959 10213293684756871697 15962873334512893684 5518634415588698118 8076042478628884834 587766398175149037 10842564629415770504 8543892149198102199 1546356521315238648 10802108434701136244 206290411389256418 9291286468258079957 15245758242245005912 16824079111921571286 14127922218690032818 3890076611720445765 16157303087898661658 2949635154906557831 4074281788511243515 4383826891873838213 1707370865455300746 15196349967350879370 3466397708870524908 7042671802479993521 8627876013092930697 3438645887208525734 3290074566938249774 394291744783198882 13636346502715693650 459728158006995844 6069550688074421642 13738225095540234485 2096155209253456187 7995529842063605283 2588566300057327483 618416951914148066 15580035821079666630 11395731481241829268 15903818432175810541 15179151820542237090 14927610342860721151 11227683380451386588 9586379862681657540 617953050625079675 11505938127442076363 15593509231125511568 17527346848269189284 11805663253700180695 8358967927818891879 3551564054437655804 8621293594966657462 17635721343222348146 9688772841485590906 13984102076391124503 6823903734805098633 9799121623413319305 3714450389881282617 14908920989185136270 1787590121331439140 7963276779366879197 5462920145025199984 11991207090181275313 18246788529475537088 9501691079204113112 6291875167914421299 3440614024864745129 4556520730065271679 9988398307413665530 6122068881347414932 6862595379769532969 333028522323954467 7651122649125756969 13157441143801140781 15974851930815024233 8964377950262194198 10259025784697027680 449930416115502961 17750015445646419485 4845360312745292180 5049072975942963919 51283222875149924 13999043516029207062 16830454292802601474 3037326547574089738 3243486488246540474 4373151191538216216 10831363053084244780 420024269488597226 2073677050867611687 13439546875558957665 17992039162674648216 8612617905301483273 284761377521819865 15825017681388949660 3672281702445014877 5920735687575137075 15769240057210088403 15676764540357110917 12285883980154337520 2611102061696178522 7372508618886401801 932398613234554446 17608721719387939431 11848443031009528938 2815612206859798287 7251151110620204522 18442401678251654045 16250581386970958242 4631119765047160169 7269175494570696387 17694382178417270129 10686600497365778393 7482798291532862223 14771308584858255403 1042594003998810026 12132122779289481423 4384228206557564580 1144321752318264466 15510564976830195574 5668238269728500911 5254534902489993974 16969386101672656844 14756364711848517873 104164019921032463 8774882852676409606 13045460978974485410 11630093386252633040 5151167074953577835 12334373989454388043 3356565679800115464 909934478411302392 12620361047871322659 9794130547387378959 11156265078802868193 10768860871563996405 6711276490933401084 17644281979929345536 5354151128578648626 15922820000884802034 7984922201275317845 1403829891857284905 687547015679711496 459342046574786257 15029973494279530733 18437670574251799713 2451807264394596462 13469934362437372761 16231290127226935446 11196312270457012573 4789453020203788906 11693464508522387465 1189065606941572051 9353489368334566960 10338689281984703794 7722195106924104316 3899000260165667131 8339275972844941386 14708238255365427833 7475976376646528567 10207056848237601626 14395563593383260368 11775084582129328417 15751037629340819516 16269147039268719809 10271107585374476623 10458287161156046676 11014217254332159678 14836343050047866839 15664675551505950742 14428026705847412734 7190313343000247580 4549143514092564489 11432837648002132660 13232138081028454409 10798924803602367273 9112880681477441803 1889532527297740731 18332252849388521327 8739877675292637189 16758698198587265931 14369722177603023196 11607534031875207202 10177421280448129706 7550492782160842952 12831226982479102231 17846208460971501217 16162715138719101620 1601841691379834899 14075075495562216042 4426625756616891437 12540926354742577872 13814311206922619838 8900634705422844237 11445426222164905318 16249911328802440025 13631245524488052195 4183168420279536644 12393605851015910474 8899537464481913787 17262047558806681198 10411348215710367529 1991772302410186273 15892008590474512350 17175539198184789585 9689860671320058171 4915461601616607816 13090360112433209244 6583625932609928687 6057308258468826291 2027447284328294064 16622771612624142370 9949116044076852625 18338541985726738762 13875199527835085076 14181216244668633019 17225916484608832554 17442781347357203382 13044273160771454890 9516203553556959061 5703130911640201879 1826913337529385214 284
next_genome_id: 10100
next_species_id: 35
threshold: 6
innovations:
  next_node: 14
  next_innovation: 24
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 13, 22], [1, 5, 1], [1, 6, 6], [1, 8, 12], [2, 5, 2], [2, 6, 7], [2, 9, 14], [2, 12, 20], [3, 5, 3], [3, 6, 8], [3, 11, 18], [4, 5, 4], [4, 6, 9], [4, 10, 16], [7, 5, 11], [8, 5, 13], [9, 6, 15], [10, 5, 17], [11, 5, 19], [12, 5, 21], [13, 6, 23]]
  splits: [[0, 5, 7], [0, 6, 13], [1, 5, 8], [2, 5, 12], [2, 6, 9], [3, 5, 11], [4, 5, 10]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.037857620086808, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9831996269400574, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08772429560163933, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2721873821160275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9186216522034726, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4243363980270576, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.983954321232996, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8324524390749246, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9961657056075892, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5611371433701203, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5572683882517553, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8639878034765641, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08772429560163933, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.963719232299659, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2633948074688295, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7126739961984208, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8342731543924629, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5583616102395912, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9961657056075892, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5611371433701203, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2546164216020887, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0641891746253814, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1786195480972779, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11010154174501757, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9206654646333852, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4651076099272793, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.879408809927903, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7074965525481187, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.05934583414867617, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5611371433701203, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2546164216020887, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4066503754602828, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6575652180643421, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14095908850337335, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1631667805181718, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4243363980270576, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.983954321232996, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7244851557252772, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8800657410476724, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1018706866772516, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2546164216020887, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.04748773473888772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.09248954837186907, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4539899479427447, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3420692491511519, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.35763177891856585, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7897543337541235, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7244851557252772, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.46889418788853265, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.42557913060017116, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.020161384253645, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.580461708796037, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08772429560163933, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.323962451851228, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2633948074688295, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7126739961984208, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4186030513367898, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6944319638497936, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.116545957453141, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10948337278708645, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9677269374671922, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0057915229525909, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.629675346231966, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09372789233539108, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3420692491511519, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11383466278246315, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2965396661510542, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.1549288261392436, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2856717579600523, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.885092509210636, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18294361861481234, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8566843549043764, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08772429560163933, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.5917035570773144, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2633948074688295, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7126739961984208, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.3146544793173662, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5583616102395912, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.116545957453141, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.261865292646016, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.037857620086808, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.40277477272812545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4757122559255439, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2721873821160275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3420692491511519, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5382304327568252, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.578332062729307, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3964037380781793, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.360538563430733, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8042056529720405, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2546164216020887, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9831996269400574, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5376428849981435, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.47288749907891175, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8522355628518119, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0372153124561911, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7431618200801338, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.34168509621419857, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9961657056075892, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5150782432601563, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2546164216020887, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9831996269400574, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08772429560163933, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.01457636874501217, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9206654646333852, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.051508107501835, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.918297172416549, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1758508608237639, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8800657410476724, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2620150873913718, enabled: true}
  - id: 10011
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
      - {innovation: 0, source: 0, target: 5, weight: 0.9724761331149314, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6389818859339974, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08772429560163933, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2721873821160275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8965306397403525, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20155785455783537, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5357071546327388, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3700349511847514, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7399252752611832, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5611371433701203, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.705884245238049, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.40277477272812545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.09248954837186907, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2721873821160275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3420692491511519, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.29982292903971375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.15386630537936957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3964037380781793, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9961657056075892, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.42557913060017116, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.705884245238049, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.40277477272812545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3058659403493845, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.33590737435239304, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7234063867432042, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5382304327568252, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.983954321232996, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2213756877435378, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.46889418788853265, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5611371433701203, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.037857620086808, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4815909775693528, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.48079075232485047, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8758797585180986, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9186216522034726, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7663382866301318, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.983954321232996, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09517579410487614, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9961657056075892, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1018706866772516, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2546164216020887, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0057915229525909, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2588853492381035, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7390974954676084, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8016502342733216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0372153124561911, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3469308935993982, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.939177231476087, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1273515818994815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.885092509210636, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2529853665162682, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5774087735628107, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.11956365682640643, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2721873821160275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6303377412817659, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9445888831597203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6634227681082083, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9303947631122123, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.25734245452565957, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.115638985329783, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6657382490324362, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.07619335368030289, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1786195480972779, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2721873821160275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8230179248576664, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5107289168392193, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5271277504401441, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9976983037515967, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.46889418788853265, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.42557913060017116, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2546164216020887, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0641891746253814, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6575652180643421, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2721873821160275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9206654646333852, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2769033439321162, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.918297172416549, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.546215803816259, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8800657410476724, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5611371433701203, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.662822809904841, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9831996269400574, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3058659403493845, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1854415046135069, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3420692491511519, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1827847937161371, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.621914842901085, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.081831851287608, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.031061180537776414, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.902274164131153, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7798578726046071, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.40277477272812545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.09248954837186907, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2721873821160275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3420692491511519, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8764076444016429, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2128495458455284, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.321033462996526, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.46889418788853265, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6091443905707281, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.037857620086808, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9831996269400574, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08772429560163933, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2721873821160275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2176612162167235, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4146228066861183, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7431618200801338, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5134745003175254, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.44800778019990095, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5611371433701203, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7492928061983213, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.40277477272812545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4374922995019691, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.963273205401045, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3420692491511519, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4243363980270576, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.385363320459625, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8324524390749246, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7782361774817095, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5611371433701203, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2546164216020887, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.104023539289026, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1786195480972779, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.661081833147772, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3791663601806178, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6646633332959934, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6634227681082083, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.747451536737905, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7399252752611832, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.868416996063903, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.037857620086808, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.512552175521295, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4725205449738833, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0820098936568832, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8722750950776399, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4243363980270576, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.385363320459625, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6016499932164237, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5173223467759474, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3417398782803754, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.037857620086808, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.534323008652101, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.170481547162053, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2721873821160275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9186216522034726, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4243363980270576, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.983954321232996, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.367048366632459, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04656087952148711, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1018706866772516, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.037857620086808, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4066503754602828, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.19536294716348637, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3185321873152405, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9186216522034726, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4243363980270576, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.976667055459014, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5015434308287414, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9961657056075892, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1018706866772516, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7725456111922913, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7310787918465491, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1786195480972779, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.15911603101453076, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9186216522034726, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5729797245212856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3327049286528534, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7074965525481187, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9961657056075892, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4979316363953301, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.037857620086808, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7536923516974978, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.22379387013094815, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2721873821160275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.07366187293743864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4243363980270576, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7897543337541235, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5060049802127102, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.16044805598948786, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.42557913060017116, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.014321535680375, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9831996269400574, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08772429560163933, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2721873821160275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.410457869782802, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5382304327568252, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4427470064642576, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6401171740721896, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.46889418788853265, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6662292567569237, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6657382490324362, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.584412115325156, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1786195480972779, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.08408792800761584, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.068770157339812, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08539093363590466, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.029377684109873514, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8324524390749246, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4195863979489077, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9112268266151167, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2529853665162682, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.40277477272812545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.11956365682640643, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09372789233539108, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2424736266980606, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7925239202174004, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5056283569684112, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9852167304406254, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21643224836334113, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.115638985329783, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7798578726046071, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0057915229525909, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1548991466978515, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2721873821160275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.47622231280136795, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1745421124783463, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2128495458455284, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.321033462996526, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1273515818994815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.885092509210636, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.037857620086808, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2574271871290525, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4757122559255439, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07265614932583042, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9900268599409494, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8552340202141284, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.578332062729307, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8586618028666148, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2812629065171443, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.40760333919508085, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.037857620086808, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9831996269400574, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0300506081546289, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2721873821160275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3744275798953414, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.263491481932124, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7431618200801338, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.0008772585568632696, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9961657056075892, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5169427220457373, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.04767421668041827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7287963341535868, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.31308282927659326, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9330742903204294, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3420692491511519, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7126739961984208, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.115479210440822, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5752144179614334, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5626987074099228, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10948337278708645, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.28822310084264946, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4066503754602828, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10579029735234402, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14095908850337335, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3420692491511519, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18937538372323426, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.266985552515889, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8324524390749246, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.01422917177019414, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1018706866772516, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2546164216020887, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4066503754602828, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1035230121802553, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14095908850337335, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9186216522034726, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7336291129289094, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7871614353735998, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.46685830336831313, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1627036378338922, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5150782432601563, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3299754184187087, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2103242431633676, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1548991466978515, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2721873821160275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9186216522034726, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11383466278246315, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.578332062729307, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.321033462996526, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1273515818994815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5611371433701203, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.037857620086808, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7106013105134991, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08772429560163933, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9503215849321371, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9186216522034726, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4243363980270576, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0291014416000306, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8324524390749246, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9961657056075892, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5611371433701203, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8909407936267868, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8566843549043764, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6762804735575846, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.2457785297440225, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2633948074688295, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7126739961984208, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3898284322403037, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7074965525481187, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.48298571423533904, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5611371433701203, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.705884245238049, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.40277477272812545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1786195480972779, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2721873821160275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8849860227985947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5382304327568252, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7897543337541235, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.422414952516443, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8547524710726675, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5611371433701203, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9724761331149314, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6389818859339974, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3151776641405748, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.4233119808282506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7073969524969597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8235830013998856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.235372321110151, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3700349511847514, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.42618153888914345, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5611371433701203, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9724761331149314, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.0609724430864671, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.48079075232485047, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.4233119808282506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7234063867432042, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9343423140418811, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.235372321110151, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2213756877435378, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9961657056075892, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.09181733580334539, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.662822809904841, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4066503754602828, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10579029735234402, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.29303975764701357, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7943677259729383, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1827847937161371, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.14623538803888048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2213756877435378, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6204727672387617, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1018706866772516, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.03427426542802725, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4066503754602828, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4757122559255439, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14095908850337335, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.38424018863725323, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.02269591454211517, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.578332062729307, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.184433979919561, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.709254026340453, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1659495205095708, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2546164216020887, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.026847768274127, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1786195480972779, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9861818098296493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5583248784677862, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.12147143986333786, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3898284322403037, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9366862823292046, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7098866537890274, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8082947187434989, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07996191856339474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.026847768274127, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1786195480972779, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4872045678905459, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.068770157339812, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08539093363590466, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6885511190993368, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7074965525481187, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7245098989585779, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45350546843200823, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2546164216020887, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.687891294815534, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4374922995019691, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13934026269112829, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8722750950776399, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4243363980270576, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.385363320459625, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1377641197259481, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7782361774817095, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.07239411776412508, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7725456111922913, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9831996269400574, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10579029735234402, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14095908850337335, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7943677259729383, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4243363980270576, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.983954321232996, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.184433979919561, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.709254026340453, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5611371433701203, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.037857620086808, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2574271871290525, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4757122559255439, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2721873821160275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9186216522034726, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8552340202141284, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.983954321232996, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5015434308287414, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.046366018504410134, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5611371433701203, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2529853665162682, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.40277477272812545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.44609764777619676, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3842803725804366, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3420692491511519, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7925239202174004, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8455187748044536, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3964037380781793, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8096428043936639, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.115638985329783, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1548234857103972, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7237931200266968, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14143684668056491, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14095908850337335, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4279958722598268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4243363980270576, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.983954321232996, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3964037380781793, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.46889418788853265, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1018706866772516, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2546164216020887, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8566843549043764, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08772429560163933, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9610644810430513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2633948074688295, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0372153124561911, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9791147005156078, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.3525993087658925, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1273515818994815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5150782432601563, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.404855621416818, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.316888983056452, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.16371420734629202, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2721873821160275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3791663601806178, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3177483300451322, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3898284322403037, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7630057865140096, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.48298571423533904, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5096369349404974, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7725456111922913, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.512552175521295, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.49096867626357943, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.09650437566884418, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.068770157339812, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.12147143986333786, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3898284322403037, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.299288963507211, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.48298571423533904, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8788108460797998, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1297043648790861, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.43546309522511806, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1786195480972779, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2979378110299387, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3420692491511519, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5896440661000095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8455187748044536, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3964037380781793, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4195863979489077, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45350546843200823, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7725456111922913, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.18695237177332413, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18734570340613083, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.15911603101453076, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9186216522034726, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.29982292903971375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.15386630537936957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8324524390749246, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9961657056075892, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6085504593697594, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7492928061983213, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.40277477272812545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.46495622839812933, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2721873821160275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.735712380481791, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4182622548287275, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.0603252472410896, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3964037380781793, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6297043186607086, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7622232172225176, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2546164216020887, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9530652896494467, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1786195480972779, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11010154174501757, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3791663601806178, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7373031871632567, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6634227681082083, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7074965525481187, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.48298571423533904, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5611371433701203, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7725456111922913, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5323316074720128, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10579029735234402, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8494772953561527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.120139858123998, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4243363980270576, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3898284322403037, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5015434308287414, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9961657056075892, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1018706866772516, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.037857620086808, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2574271871290525, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10579029735234402, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.17795100890053006, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9186216522034726, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4243363980270576, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7262010419306961, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8586618028666148, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.046366018504410134, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5611371433701203, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5417676892079157, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.512552175521295, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4374922995019691, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.016708716477843645, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8722750950776399, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4243363980270576, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.385363320459625, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.04080561899514212, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7782361774817095, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4567576808271663, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8236201167552264, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7127409590493102, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9921283761333105, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2866983034457615, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09746803058217024, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4243363980270576, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.385363320459625, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6884169371214541, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6878541123818052, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.07239411776412508, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3957013251774971, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9831996269400574, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08772429560163933, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14095908850337335, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3249374162326427, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4243363980270576, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.983954321232996, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8324524390749246, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9961657056075892, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9944501104567096, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1572311797902177, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9831996269400574, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08772429560163933, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.2457785297440225, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2633948074688295, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1827847937161371, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.983954321232996, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5583616102395912, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.116545957453141, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8748482520401877, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7725456111922913, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9831996269400574, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18734570340613083, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2721873821160275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6499767731275432, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.44225259280851403, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.15386630537936957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8324524390749246, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7356782576084406, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5611371433701203, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2546164216020887, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.40277477272812545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9587384480581639, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2721873821160275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8522355628518119, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0372153124561911, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7897543337541235, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.365582673915712, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.34263449767184495, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.42557913060017116, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3604292297908183, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.025251364189559145, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.48079075232485047, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.963273205401045, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7073969524969597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8235830013998856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.0518918206643644, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3964037380781793, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7399252752611832, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8063012884182986, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6657382490324362, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4066503754602828, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10579029735234402, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1473090118989837, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7943677259729383, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4243363980270576, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.05161892132277013, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.184433979919561, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4195863979489077, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1018706866772516, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2546164216020887, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.21051110506578455, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15563291822284533, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0686276359788835, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9206654646333852, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.35763177891856585, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.918297172416549, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6762030438104902, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8800657410476724, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5096369349404974, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1092356362031373, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5148836642318049, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.30396345378976797, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.4233119808282506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9186216522034726, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.901732970931931, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.983954321232996, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8324524390749246, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9348955546317669, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5611371433701203, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.037857620086808, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9234032233229048, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08772429560163933, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.15790569917852693, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0836668718018707, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0372153124561911, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.983954321232996, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.28913995347129, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1273515818994815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7722030146462964, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.037857620086808, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9831996269400574, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08772429560163933, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2721873821160275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8965306397403525, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4243363980270576, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4434369627762258, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6016499932164237, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9961657056075892, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6092898952880127, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.705884245238049, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4066503754602828, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.09248954837186907, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2739487105344788, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9186216522034726, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4243363980270576, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7897543337541235, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3964037380781793, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.46889418788853265, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.023961297820176475, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.037857620086808, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8465836789980956, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1035230121802553, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7390974954676084, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8522355628518119, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7311810674176447, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.578332062729307, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.948442909390055, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1273515818994815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5611371433701203, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.037857620086808, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2574271871290525, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18734570340613083, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.40369793599817594, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3590071992987613, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.105060245602196, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.15386630537936957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8627282838778445, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.046366018504410134, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5611371433701203, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5026455008965753, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0928675783971997, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.48079075232485047, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.4233119808282506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6670618595858474, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.789792481352574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.6321867377023658, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3700349511847514, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7399252752611832, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5611371433701203, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2546164216020887, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3484529243216168, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1786195480972779, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.43084411673857365, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24365827837512577, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1241917030139588, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6634227681082083, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8795941434047589, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.48298571423533904, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5096369349404974, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.854259497603934, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4066503754602828, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.09248954837186907, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14095908850337335, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7943677259729383, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5382304327568252, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.773631048822557, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3964037380781793, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.46889418788853265, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8937403237005153, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.211591364001582, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4066503754602828, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3058659403493845, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14095908850337335, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7234063867432042, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1827847937161371, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.983954321232996, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2213756877435378, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9961657056075892, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5611371433701203, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4136344117498205, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.512552175521295, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4374922995019691, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.020900693386841807, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.039054687565392765, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4243363980270576, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.385363320459625, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3701798753275714, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0167893720993553, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.07239411776412508, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.662822809904841, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9831996269400574, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3058659403493845, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.33590737435239304, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7234063867432042, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1827847937161371, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.03704827792943455, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2213756877435378, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9961657056075892, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5611371433701203, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9724761331149314, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.40277477272812545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.09248954837186907, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3530264890598664, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9393123903538294, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5382304327568252, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.4372604181272406, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9440720038418773, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.46889418788853265, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5611371433701203, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2980397600754066, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4066503754602828, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1035230121802553, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14095908850337335, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9186216522034726, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0372153124561911, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.16354246408712325, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.1963111627103142, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9961657056075892, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.881645926330261, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.694803895010278, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7497707393759295, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08772429560163933, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.434262674310646, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3791663601806178, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6646633332959934, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8310555031886835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9303947631122123, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23233070683998808, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5096369349404974, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7725456111922913, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.277544512181727, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1786195480972779, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11010154174501757, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.068770157339812, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.12147143986333786, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6105817158058624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7074965525481187, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.48298571423533904, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5611371433701203, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6657382490324362, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.40277477272812545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1786195480972779, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2721873821160275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.068770157339812, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5382304327568252, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7897543337541235, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3255420807299723, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.46889418788853265, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45350546843200823, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7725456111922913, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4066503754602828, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10579029735234402, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.18845105334076, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9983449602915304, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11739998840604171, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.15386630537936957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8324524390749246, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4171703681833758, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1018706866772516, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7798578726046071, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0057915229525909, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7888850747207943, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2721873821160275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.47622231280136795, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11383466278246315, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2128495458455284, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.321033462996526, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1273515818994815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.885092509210636, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.578827813702119, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9831996269400574, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4374922995019691, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.589458776137506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8722750950776399, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4243363980270576, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.983954321232996, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8324524390749246, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9961657056075892, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5611371433701203, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.037857620086808, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1384536244813328, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08772429560163933, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2721873821160275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8387318413876674, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.263491481932124, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7431618200801338, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9891396755000696, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.228188499555943, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5611371433701203, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0466368703846156, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0641891746253814, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03365271347167942, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7168417318054054, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19273741330449268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.35763177891856585, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.918297172416549, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9558841297197815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8800657410476724, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5611371433701203, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7486673860482806, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9831996269400574, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08772429560163933, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3752230886669132, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1973616908860163, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.263491481932124, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7609276273888097, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8546339595468688, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.265289540571097, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5611371433701203, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.577895246986027, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.026847768274127, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3978295022503898, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11010154174501757, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3791663601806178, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.12147143986333786, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3898284322403037, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7074965525481187, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.059598293765414645, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9335305010958881, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7798578726046071, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.97076761641799, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.09248954837186907, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.17406359975838093, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.47622231280136795, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5382304327568252, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5968639378901576, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3964037380781793, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6932308454194053, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.42557913060017116, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7545380963480979, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.40277477272812545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.37310940742619947, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.963273205401045, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3420692491511519, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7925239202174004, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.266985552515889, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8936850035457747, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5513751008941988, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5611371433701203, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7798578726046071, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2840405433135487, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1548991466978515, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2721873821160275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.47622231280136795, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11383466278246315, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07453141106632433, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.321033462996526, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6286414931330435, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.885092509210636, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5636494478581444, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0057915229525909, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1548991466978515, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.40428845333603847, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9186216522034726, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4243363980270576, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.983954321232996, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8324524390749246, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9961657056075892, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.885092509210636, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5652342121339917, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.512552175521295, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08772429560163933, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.28423569050828273, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9186216522034726, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4243363980270576, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6295811142788448, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5583616102395912, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7782361774817095, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.07239411776412508, enabled: true}
species:
  - id: 0
    best_fitness: 1.8425018742987715
    last_improved: 14
    created: 0
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10048, 10049, 10050, 10051, 10052, 10053, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10098, 10099]
    representative:
      id: 9933
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.2546164216020887, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.8566843549043764, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.08772429560163933, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 4.076592094145878, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.02919769265285066, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.8235830013998856, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.8310555031886835, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.48398697380259614, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.5359459050419622, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.3345246324325307, enabled: true}
  - id: 33
    best_fitness: 0
    last_improved: 98
    created: 98
    members: [10006, 10015, 10047, 10054, 10055, 10067, 10076, 10089, 10097]
    representative:
      id: 9962
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.656484516827299, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.6389818859339974, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.05900212791758136, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 3.4233119808282506, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.28510796030678665, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.4243363980270576, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.4567823282332789, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.9201140357980653, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.5359459050419622, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.5611371433701203, enabled: true}
  - id: 34
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10075]
    representative:
      id: 10075
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.037857620086808, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.8465836789980956, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.1035230121802553, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.7390974954676084, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.8522355628518119, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.7311810674176447, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.578332062729307, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 3.948442909390055, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.1273515818994815, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.5611371433701203, enabled: true}
champion:
  fitness: 1.8425018742987715
  generation: 14
  genome:
    id: 1473
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.037857620086808, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9831996269400574, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08772429560163933, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2721873821160275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9186216522034726, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4243363980270576, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.983954321232996, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8324524390749246, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9961657056075892, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5611371433701203, enabled: true}
history:
  - [0, 5.601437194328043e-212, 5.6014371943280435e-214, 0, 0, 10, 1, 6, 10, 0]
  - [1, 6.036934230685391e-40, 6.036934230685392e-42, 6.006673718170884e-41, 0, 144, 1, 6, 10, 0]
  - [2, 1.3054052229268772e-35, 1.305465592269184e-37, 1.2988611917996645e-36, 0, 242, 1, 6, 10.01, 0.01]
  - [3, 1.3054052229268772e-35, 1.3054052229268772e-37, 1.2988617971456154e-36, 0, 300, 1, 6, 10, 0]
  - [4, 5.9842242436673546e-18, 5.984224243667355e-20, 5.954227943277875e-19, 0, 424, 1, 6, 10.02, 0.02]
  - [5, 5.9842242436673546e-18, 5.984225220492537e-20, 5.954227933460504e-19, 0, 500, 1, 6, 10, 0]
  - [6, 5.9842242436673546e-18, 5.984224243667355e-20, 5.954227943277872e-19, 0, 600, 1, 6, 10, 0]
  - [7, 0.049692329046906125, 0.0004969232904690614, 0.004944324312223986, 0, 738, 1, 6, 10.01, 0.01]
  - [8, 0.049692329046906125, 0.0004969232904690613, 0.004944324312223979, 0, 800, 1, 6, 10, 0]
  - [9, 0.049692329046906125, 0.0004969232904690613, 0.004944324312223979, 0, 900, 1, 6, 10, 0]
  - [10, 0.049692329046906125, 0.0004969232904690613, 0.004944324312223979, 0, 1000, 1, 6, 10, 0]
  - [11, 0.049692329046906125, 0.0004969232904690613, 0.004944324312223979, 0, 1100, 2, 6, 10, 0]
  - [12, 0.049692329046906125, 0.0004969232904690613, 0.004944324312223979, 0, 1200, 3, 6, 10, 0]
  - [13, 0.049692329046906125, 0.0004969232904690613, 0.004944324312223979, 0, 1300, 1, 6, 10, 0]
  - [14, 1.8425018742987715, 0.018921942033456776, 0.1833433526291271, 0, 1473, 1, 6, 10, 0]
  - [15, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 1500, 2, 6, 10, 0]
  - [16, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 1600, 2, 6, 10, 0]
  - [17, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 1700, 2, 6, 10, 0]
  - [18, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 1800, 3, 6, 10, 0]
  - [19, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 1900, 3, 6, 10, 0]
  - [20, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 2000, 2, 6, 10, 0]
  - [21, 1.8425018742987715, 0.018425127428057683, 0.18332661085719698, 0, 2100, 3, 6, 10, 0]
  - [22, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 2200, 1, 6, 10, 0]
  - [23, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 2300, 2, 6, 10, 0]
  - [24, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 2400, 2, 6, 10, 0]
  - [25, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 2500, 3, 6, 10.01, 0.01]
  - [26, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 2600, 1, 6, 10, 0]
  - [27, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 2700, 1, 6, 10, 0]
  - [28, 1.8425018742987715, 0.031168560790336364, 0.22184778289957865, 0, 2800, 1, 6, 10, 0]
  - [29, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 2900, 2, 6, 10, 0]
  - [30, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 3000, 1, 6, 10, 0]
  - [31, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 3100, 1, 6, 10, 0]
  - [32, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 3200, 1, 6, 10, 0]
  - [33, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 3300, 1, 6, 10, 0]
  - [34, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 3400, 1, 6, 10, 0]
  - [35, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 3500, 1, 6, 10, 0]
  - [36, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 3600, 1, 6, 10.01, 0.01]
  - [37, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 3700, 1, 6, 10, 0]
  - [38, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 3800, 1, 6, 10, 0]
  - [39, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 3900, 1, 6, 10, 0]
  - [40, 1.8425018742987715, 0.018425246109495624, 0.18332659894003037, 0, 4000, 2, 6, 10.01, 0.01]
  - [41, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 4100, 1, 6, 10, 0]
  - [42, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 4200, 1, 6, 10, 0]
  - [43, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 4300, 1, 6, 10, 0]
  - [44, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 4400, 1, 6, 10, 0]
  - [45, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 4500, 1, 6, 10, 0]
  - [46, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 4600, 1, 6, 10, 0]
  - [47, 1.8425018742987715, 0.018425018742987728, 0.1833266217772683, 0, 4700, 1, 6, 10, 0]
  - [48, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 4800, 1, 6, 10, 0]
  - [49, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 4900, 1, 6, 10, 0]
  - [50, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 5000, 1, 6, 10, 0]
  - [51, 1.8425018742987715, 0.01842501888520919, 0.18332662176297407, 0, 5100, 1, 6, 10, 0]
  - [52, 1.8425018742987715, 0.018425018742988047, 0.18332662177726824, 0, 5200, 2, 6, 10, 0]
  - [53, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 5300, 3, 6, 10, 0]
  - [54, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 5400, 2, 6, 10, 0]
  - [55, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 5500, 3, 6, 10, 0]
  - [56, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 5600, 3, 6, 10, 0]
  - [57, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 5700, 1, 6, 10, 0]
  - [58, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 5800, 2, 6, 10, 0]
  - [59, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 5900, 3, 6, 10, 0]
  - [60, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 6000, 4, 6, 10, 0]
  - [61, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 6100, 3, 6, 10, 0]
  - [62, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 6200, 2, 6, 10, 0]
  - [63, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 6300, 1, 6, 10, 0]
  - [64, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 6400, 1, 6, 10, 0]
  - [65, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 6500, 1, 6, 10, 0]
  - [66, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 6600, 2, 6, 10, 0]
  - [67, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 6700, 2, 6, 10, 0]
  - [68, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 6800, 1, 6, 10, 0]
  - [69, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 6900, 1, 6, 10, 0]
  - [70, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 7000, 1, 6, 10, 0]
  - [71, 1.8425018742987715, 0.018425019396790164, 0.18332662171155784, 0, 7100, 2, 6, 10, 0]
  - [72, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 7200, 1, 6, 10, 0]
  - [73, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 7300, 1, 6, 10, 0]
  - [74, 1.8425018742987715, 0.018425023801354624, 0.18332662126888924, 0, 7400, 1, 6, 10.01, 0.01]
  - [75, 1.8425018742987715, 0.018425404333767336, 0.18332658306407734, 0, 7500, 1, 6, 10, 0]
  - [76, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 7600, 2, 6, 10, 0]
  - [77, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 7700, 1, 6, 10, 0]
  - [78, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 7800, 1, 6, 10, 0]
  - [79, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 7900, 1, 6, 10, 0]
  - [80, 1.8425018742987715, 0.01842501874299536, 0.1833266217772668, 0, 8000, 1, 6, 10, 0]
  - [81, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 8100, 1, 6, 10, 0]
  - [82, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 8200, 1, 6, 10, 0]
  - [83, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 8300, 1, 6, 10, 0]
  - [84, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 8400, 2, 6, 10, 0]
  - [85, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 8500, 3, 6, 10, 0]
  - [86, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 8600, 1, 6, 10, 0]
  - [87, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 8700, 1, 6, 10, 0]
  - [88, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 8800, 1, 6, 10, 0]
  - [89, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 8900, 2, 6, 10, 0]
  - [90, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 9000, 1, 6, 10.01, 0.01]
  - [91, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 9100, 1, 6, 10, 0]
  - [92, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 9200, 3, 6, 10, 0]
  - [93, 1.8425018742987715, 0.03685003748597543, 0.2579502624018276, 0, 9300, 4, 6, 10, 0]
  - [94, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 9400, 2, 6, 10, 0]
  - [95, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 9500, 3, 6, 10.01, 0.01]
  - [96, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 9600, 2, 6, 10.08, 0.07]
  - [97, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 9700, 3, 6, 10.15, 0.08]
  - [98, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 9800, 3, 6, 10, 0]
  - [99, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 9900, 2, 6, 10, 0]
# checksum fnv1a64 9548d0d13992dc66
