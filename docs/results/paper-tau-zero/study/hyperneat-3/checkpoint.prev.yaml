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

rng: 12221367845928073038 18015057743763379502 11453726661321045893 1393424881536827700 8272695041558135880 13811264893790389245 9663823024019050689 16204155179858266783 2836472738938783423 12256352433855864893 16847731797844233022 7619653869839741605 10697396571933559006 16322227624707031904 1061600665843277063 8887605369645199245 3501430140159726783 3012459211360203113 13166993624875340934 17441143923934006347 9275666888773429461 12832575135750679267 1939982023014659476 5596462390382915242 14517811632234856123 5961533300709184643 9497743058566770771 385955840505684829 6161004886900808815 17489219668140872236 318800165436029981 12332428264851672134 858393150386209437 13585076672723305391 2774916559295948624 17383947590557163980 14265493805502850273 3472584098964696380 18071610756329516592 3591736893701478647 17534701201170939163 10456532215755330679 17970239515953291190 12526390705733857388 2092437087229562904 547835849976243625 17135708037431521046 18339104346946378166 1229581841886979054 8656950504108158994 1163808010878090279 14626649013460265908 5371817052905004213 9581370163807773293 5701368773364719872 17516114652352807801 13045144576937799667 7510066078938033092 12828162575416145053 18418631566012200672 9708426795451473188 14704224991573976182 5706073937753580897 17689310044485640704 15414263670769692075 11857133969890419373 5167919101434075059 15821911931904235669 16547463581320397806 16622136812306227831 11059047340477229948 5932748366641833966 1898816727866905945 16332727177598466565 599169929428973231 14784965208088629759 10805768818337773013 15160741506757801016 5060898064622888449 7343860273572810260 11256911811237320238 9499209648726075151 12944191054507333091 11810518434041118449 8770878262800976582 11257603697055993522 18215461790558974161 1508214073518893515 9412401048466205013 10773134775299886078 4032125584610666095 2960239174467720734 4115189577438449843 17571382526369759895 6867550741059418359 16522665976249384139 15316723725956222383 11760103195797431875 12158840745561661736 933188603312558483 550399554380906779 13010968382109645897 9401061700992698123 732562121011756767 11116942545072322827 17353615697469272002 465778108017607108 16810832145408051782 1944309072815998554 3279055831301243735 1971489083655624226 11584778662593291753 6870746765432776595 17116687976755683418 17711267070627423518 3461233122307042124 8837911842281253852 6987133315913851280 11195279607682632462 13329158490565467356 9678989499262593651 1298137568174400476 9827943133188794451 17211832603171184639 4106583439571301735 5042200474046699915 4702297080719102879 7377998942321304034 2148512173378063312 15316662273070529314 6355822748994759630 10795640241511293257 8381631702028099972 18093979615426156837 18170308677342150033 7614101267975610377 14373348241499029417 5941577519231016878 12827783318928343738 1878306749891715206 13549622345365732222 2035304645544077183 12679078718298859866 7436222447256659524 17030562508603370996 10701768592486554985 13385222957824418603 13980989505859394367 15977100313887807404 602448151914353221 4002284803401703384 11722151288661872338 12672496394772212767 11651398376021569909 17058915118484083844 4069240841567199245 14739391015233497366 3024752216439422870 6624234246608610322 13246435824875882225 3292611598012271987 352703153282454904 9575339871273122528 12270904650146450109 9194904504298329441 16880333875836640994 9616956607838329177 6433369335274191057 16225618391250201082 3673208448062286391 2987286585227429212 2303648549489341364 2895037097959168478 4847470387728435182 822451913681949232 8803049165903236493 9833591804958279445 9057591232146841610 12384681098710632793 7658231319797587862 5207839248085229441 12348706169415672798 14701296274133027114 15319849414657594778 10719945441674456387 14803513000498235908 1173510660741359819 4274970658226402716 5908555978234662828 16130239675416238891 4429913361119384512 10172989815456998745 13396198119630874387 11104133409656117559 848063486924814498 15206480933617284318 3270547891551699556 2930520521354745145 2147721133418798983 5343874937117497397 9155388635627804770 12156642958159693190 14464516600116232412 14549836034786304746 16741858315440648852 5668018367841403751 11687824104228064257 1731662329185301183 12356325618637006210 2581284492411421142 7962246687049900890 18060109149944339776 10328919611122053517 18429749693980872876 9304937137754882421 7050233167161907119 18216074397539615448 17058519371576184914 1725509043562213392 13873139187307358254 6556559508048105621 767802180788481556 4821700849109464492 11593752699933373273 8283602863148111744 3782782921713183129 2713801664946866326 2009094741437560461 927014532325933841 10179983685540674731 1938459242064983187 5664995844232481693 4135715513472712813 4699542550842192545 14908600291640556328 12391516091677205786 4901010827707109652 6200469460478603092 4651245464982720690 18263031580301292982 16369847753765714012 2947279900687631251 18139405822081392299 12086501580516893642 3729655204422045189 2143198077158350051 698958907066294470 7101758699015013444 12167047506630681759 9342823255347726633 12117748267921317372 4317456346311025469 18307680508150589432 6052525036428156589 6678252312284271091 12567498967469993702 428753277559588420 15633659842947204485 12979271416638758007 5510255758595040080 6680091869431471951 7193721838407871024 3229787286107235229 13538438001083673447 13087377039653890127 3214314625166687481 7554316246757119275 10766015194045899785 3727318349468542620 13708932798843008178 4234194181562107728 12097977305967248860 13299626561578909865 13566968944038628466 2909420450332757930 13203318054484964740 1315316147280341121 6597869711334377762 10648353499815925253 16028148481176698846 9902235845880523005 4150015949366875348 13388895915422259854 14807663650974373000 11959303900704728224 17695559615823069300 16885388660620551903 2537661001858308249 3878187010575917454 5598947952633297747 14465258209753810033 15685222631431998153 10667509594867699962 7446516941877566112 15548445061483204636 6036699230080964706 2152640352902669048 4976953977755769902 17292575381275723827 526660857882276840 507797215365764382 3910226840998960121 10539334818376267124 11441923624719081494 9050180894288099448 4971951678716543632 9386419964109686527 15838247022714784807 4659826069711499169 6298198421338080085 11856602238332258513 7300526325518425002 278
next_genome_id: 10000
next_species_id: 30
threshold: 6
innovations:
  next_node: 13
  next_innovation: 22
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [1, 5, 1], [1, 6, 6], [1, 11, 18], [1, 12, 20], [2, 5, 2], [2, 6, 7], [2, 10, 16], [3, 5, 3], [3, 6, 8], [4, 5, 4], [4, 6, 9], [4, 8, 12], [4, 9, 14], [7, 5, 11], [8, 6, 13], [9, 5, 15], [10, 6, 17], [11, 6, 19], [12, 5, 21]]
  splits: [[0, 5, 7], [1, 5, 12], [1, 6, 11], [2, 6, 10], [4, 5, 9], [4, 6, 8]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1804290832615234, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5780230428999213, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.28179955520670275, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.17287596160196605, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1392856469096326, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11666100197817997, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8260315105009608, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.736871609625164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14699437283091832, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.056188882211349434, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07135413150245229, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.12162593731011584, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9988419377034903, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.263515640762317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4869254298384298, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05684238332991309, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2493301335578388, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5238094949707668, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2077276831159, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7469493173611748, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3059620970212695, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.198157571676151, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2857399687785747, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11145619934022677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47795483642317216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.18431045182720035, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.256181044666068, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.38750665897621156, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3703898983686589, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13558942267905932, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.43785297432306486, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5639861201013554, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.43269208522948305, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.085014099206059, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9008723999285203, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2119297104233669, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.501566713080992, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8005313549438202, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8259098773620128, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.03143994891356039, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5911316889258845, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.198157571676151, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10203454945753593, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.893096403742345, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7924642208299572, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05684238332991309, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.501566713080992, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8185256746889384, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9687377287096661, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9576785710659852, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10884111398077466, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5114930490027714, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2137284381037337, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6089046705330365, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.022588279186101956, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05684238332991309, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.501566713080992, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8782879160606951, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8259098773620128, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7469493173611748, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8520590542751245, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.7543695789832268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.721679966522147, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11145619934022677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8120881214788294, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03935917405518602, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1327479573943814, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5773791806076933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8426315207528451, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.059412212543121505, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.02838878950392694, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5780230428999213, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.009205283857806001, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.893096403742345, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.93519420625799, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05684238332991309, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.501566713080992, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8782879160606951, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8535575110890776, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9615198468730617, enabled: true}
  - id: 9908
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
      - {innovation: 0, source: 0, target: 5, weight: 1.5225415540118798, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.158316242337042, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.721679966522147, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11145619934022677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8120881214788294, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20049353972203207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.300262992453984, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5773791806076933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.45352500269640245, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.059412212543121505, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7747579321915897, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.07910091741501502, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7580017860498245, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.893096403742345, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8120881214788294, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3790457191465713, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4644690004610349, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8782879160606951, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.543080675426159, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.37991328424117665, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07135413150245229, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5784945024548557, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2137284381037337, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6089046705330365, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4869254298384298, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11666100197817997, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2493301335578388, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8782879160606951, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2820759494978601, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7469493173611748, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7747579321915897, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.12576784224009585, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7580017860498245, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.893096403742345, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4869254298384298, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05684238332991309, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2493301335578388, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9720904493130045, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8259098773620128, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7469493173611748, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4237651305212359, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5639861201013554, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2857399687785747, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.893096403742345, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9328823899900321, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9639317211486207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7648782342354614, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6423428017345176, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0023587293436147, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13558942267905932, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1804290832615234, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4076116913571559, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6384670372794149, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.17287596160196605, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.82156529005004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11666100197817997, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4293318303398532, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.736871609625164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14699437283091832, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.056188882211349434, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7747579321915897, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.1995090266841806, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7580017860498245, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.893096403742345, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.85178792707829, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3133236021870503, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8315351695468334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.469605854000964, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8259098773620128, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0320423058455338, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.901063437899671, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5780230428999213, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2137284381037337, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6089046705330365, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.022588279186101956, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.45066557183179834, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2493301335578388, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7284304753839003, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2077276831159, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.11653793785251199, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5541245569807758, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5784945024548557, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6050641516715777, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.17287596160196605, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6268628166029844, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11666100197817997, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2493301335578388, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.736871609625164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07530923837523709, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38510600462674793, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7747579321915897, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.198157571676151, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2857399687785747, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.893096403742345, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47795483642317216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.17583353989167433, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7130773328070055, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1211344635267833, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9656974744071428, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13558942267905932, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.03856576026529612, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5784945024548557, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4415478590576094, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5920000461729935, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8753396525856165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11666100197817997, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9899905069784793, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7409029890336716, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14699437283091832, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38510600462674793, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07135413150245229, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5639861201013554, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.009205283857806001, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0446456708950524, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.14428579810874576, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.608730749301337, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.501566713080992, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8894139786331536, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8259098773620128, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.25532068174715356, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.03856576026529612, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2031668001680638, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.44554079264853985, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.893096403742345, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7195441515357308, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05684238332991309, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.501566713080992, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.501965251329464, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8763718283614685, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.580767128492361, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07135413150245229, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.198157571676151, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.05974567560718659, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5425141755265102, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3491749612973174, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.599230832342999, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.17448245072910723, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1842063219528336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2077276831159, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7469493173611748, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1934175276813156, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.198157571676151, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24300071036594417, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.893096403742345, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.82156529005004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05684238332991309, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.4956082152932373, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8185256746889384, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14699437283091832, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.37991328424117665, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10884111398077466, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5639861201013554, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2137284381037337, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5666516427130859, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.24486838033515013, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05684238332991309, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3929319448062074, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8894139786331536, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7756251721246525, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3094535521510361, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3333282653946891, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.426130621056297, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4160235575587412, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.0363591456038446, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3925242108427619, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.15304486454887578, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.501566713080992, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8658231496360375, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.37890636346734663, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.03143994891356039, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7747579321915897, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.1309741048385566, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7580017860498245, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8777037779328518, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.21421763754333495, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9196814234305877, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8315351695468334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8782879160606951, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8259098773620128, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7292007176009034, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5911316889258845, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5780230428999213, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.009205283857806001, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.893096403742345, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6726712827759203, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05684238332991309, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0155550180664448, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8782879160606951, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.713499621617018, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.43333103265209805, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07135413150245229, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1094944057759224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5405754746948694, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.17287596160196605, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6971476536541569, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05684238332991309, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2493301335578388, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.11217724017884823, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14699437283091832, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.25532068174715356, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5911316889258845, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5639861201013554, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.43269208522948305, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.7086702327869316, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.14428579810874576, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.006196532427807003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1666553197043386, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2302197160305592, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.37804943952689773, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3590371612542105, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.03856576026529612, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.198157571676151, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2020159680749496, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.893096403742345, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47795483642317216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.027927951058153322, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0461745804516427, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.501965251329464, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9656974744071428, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13558942267905932, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7747579321915897, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.3087644728276313, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.30354897400201214, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.893096403742345, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7310745848769559, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05684238332991309, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8315351695468334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8782879160606951, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8259098773620128, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.259494302166987, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07135413150245229, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8415579600133412, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.05974567560718659, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.8352621401609075, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6956806348701772, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.05906962807836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.335613193901811, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1842063219528336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4248662013779707, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12522517886861106, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07135413150245229, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7659390415013332, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.04558368781898053, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8101226012336564, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3558645181970739, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9040736868793213, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5723088564171925, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8782879160606951, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2077276831159, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7469493173611748, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7747579321915897, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.1995090266841806, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7580017860498245, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.893096403742345, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.548711365549891, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.043331597340941795, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8315351695468334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8782879160606951, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6312290795827031, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1887038158833647, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.43230637293117236, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.198157571676151, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.05974567560718659, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.8352621401609075, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3491749612973174, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0987079225353287, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.34593454535537116, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1842063219528336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2077276831159, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7469493173611748, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6270946859971132, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5639861201013554, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.009205283857806001, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4230735596348447, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.14428579810874576, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05684238332991309, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.501566713080992, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.38573730337142553, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2077276831159, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1456806016492362, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9231469223254085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5639861201013554, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6347110479831057, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.0363591456038446, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.708702299920103, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.006196532427807003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.613909827655179, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.738686326841808, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8259098773620128, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.03143994891356039, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07135413150245229, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5784945024548557, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.721679966522147, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11145619934022677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6026173451166703, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.050031002150175946, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2493301335578388, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.736871609625164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14699437283091832, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.061187850820504285, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.03856576026529612, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5784945024548557, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4415478590576094, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.893096403742345, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4869254298384298, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2140121931009981, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.140968806307728, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7936913641084885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.12380988866880316, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38510600462674793, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1804290832615234, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.198157571676151, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2857399687785747, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.17287596160196605, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1392856469096326, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.02551667859971199, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9899905069784793, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.736871609625164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9656974744071428, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2511175160539526, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.43785297432306486, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5639861201013554, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2857399687785747, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.893096403742345, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47795483642317216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5426369604087238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.48979147202089823, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.374214979155692, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1053081944663903, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.03143994891356039, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07135413150245229, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.58802860587718, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.05974567560718659, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.8352621401609075, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3491749612973174, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05684238332991309, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.34593454535537116, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1842063219528336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2077276831159, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7469493173611748, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0573983257306239, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.198157571676151, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.11423988868176388, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.893096403742345, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3855324677525567, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.36069244890422036, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.335613193901811, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9448223610455728, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.37804943952689773, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3590371612542105, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5553992912461793, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.258230723801281, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7580017860498245, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.893096403742345, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8575132337909408, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05684238332991309, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2829788183395179, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.097571506532359, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5789216655449546, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.21334402918871392, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5911316889258845, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.198157571676151, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.11423988868176388, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.893096403742345, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.14428579810874576, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11357797489315435, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.31861393833610485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0767049444561927, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.664011385830505, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3590371612542105, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0356778030894587, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.43302064840091936, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.05974567560718659, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.8352621401609075, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.93519420625799, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05684238332991309, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.34593454535537116, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1842063219528336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2077276831159, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7469493173611748, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7747579321915897, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.1995090266841806, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.721679966522147, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7212337801675613, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.548711365549891, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7764876183232304, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4644690004610349, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8782879160606951, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8259098773620128, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.059412212543121505, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.801664603686269, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.715783078738761, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9823297747626105, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3488964231797518, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5103463915365269, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5204934553836895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.627356182937038, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5773791806076933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.196470155181271, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.11273167480431115, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.801664603686269, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.463911976538854, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8898605810080875, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9082000252111866, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2518813248287644, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5204934553836895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1383215276948917, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.59554036463446, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3795169439402726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.011217589572804165, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.801664603686269, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.715783078738761, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1672385848761486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.095321798157003, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7648474546073467, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5204934553836895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4644690004610349, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7724765182672153, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.196470155181271, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.608513233890172, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3283253651999345, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.715783078738761, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8898605810080875, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9082000252111866, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2518813248287644, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5204934553836895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4330915237456887, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6699437978862597, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3357472751423507, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4580048333515554, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.801664603686269, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.715783078738761, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8898605810080875, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9082000252111866, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.065797430617584, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5204934553836895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.557197880584243, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.20031947230787106, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3795169439402726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.014319414510233344, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.801664603686269, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.715783078738761, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4237341326416284, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9008123455696748, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7648474546073467, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5204934553836895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25468497548091995, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.14082968882082836, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.196470155181271, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.011217589572804165, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4189514273855393, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.715783078738761, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8898605810080875, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9082000252111866, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4560518953937533, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6003177526756747, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4644690004610349, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.821172090742772, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15461657945463592, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.011217589572804165, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.801664603686269, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.6501766007888365, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8898605810080875, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.780077051857724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7648474546073467, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5204934553836895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4644690004610349, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7724765182672153, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.196470155181271, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.011217589572804165, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.801664603686269, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.02709735488157, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8898605810080875, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9082000252111866, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5103463915365269, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5204934553836895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25468497548091995, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.59554036463446, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.196470155181271, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.011217589572804165, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.801664603686269, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.6501766007888365, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8898605810080875, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.780077051857724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2581536118015415, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.48565167440130885, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6462832283608231, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5773791806076933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9085035600766065, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.02084497505815352, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4487762707505687, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.715783078738761, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8898605810080875, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9082000252111866, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2518813248287644, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5204934553836895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25468497548091995, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3141033273459555, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4195545690866689, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.011217589572804165, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7476385221190892, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.6501766007888365, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9823297747626105, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4735765066845556, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2581536118015415, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0182155322365962, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.627356182937038, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5773791806076933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0190170743214413, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.02084497505815352, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.801664603686269, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.715783078738761, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8898605810080875, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9082000252111866, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2518813248287644, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5204934553836895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25468497548091995, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.59554036463446, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4087358784534043, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.011217589572804165, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4189514273855393, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.809481363304009, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9823297747626105, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.322223559225471, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3263622418902217, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6003177526756747, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4644690004610349, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5773791806076933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.196470155181271, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9368322228391289, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.801664603686269, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.715783078738761, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8898605810080875, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.780077051857724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.396430113376769, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.48565167440130885, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1261854541651903, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5871449436357872, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0775355871868832, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.011217589572804165, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4189514273855393, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.715783078738761, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8898605810080875, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.315613477967898, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5970961754750976, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6337556816413678, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6462832283608231, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5773791806076933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.196470155181271, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.011217589572804165, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.801664603686269, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.715783078738761, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8898605810080875, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9082000252111866, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2518813248287644, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5204934553836895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25468497548091995, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.59554036463446, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2053737776797122, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5936504440659712, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.801664603686269, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.6501766007888365, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8898605810080875, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.780077051857724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2581536118015415, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.48565167440130885, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6462832283608231, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5773791806076933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.196470155181271, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.804335621597317, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.647604333351829, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.715783078738761, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9823297747626105, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1014844578228438, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7684875668384323, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5204934553836895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.627356182937038, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5773791806076933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2364151125265996, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.042817069368059874, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8542630160031119, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.6501766007888365, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8898605810080875, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.780077051857724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2581536118015415, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.48565167440130885, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.627356182937038, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5773791806076933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9127132492282927, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.02084497505815352, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.801664603686269, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.6501766007888365, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8898605810080875, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.780077051857724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2581536118015415, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.48565167440130885, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6462832283608231, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5773791806076933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.196470155181271, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.009595549469942254, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.008751247241506444, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.6501766007888365, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8898605810080875, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1952007237986022, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2581536118015415, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.48565167440130885, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5916659294215748, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5773791806076933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2836902986325858, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.02084497505815352, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5047420464643988, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.715783078738761, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8898605810080875, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.780077051857724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4249395270129064, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.002545896708124995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25468497548091995, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.59554036463446, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9273435242984509, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.44129791347681246, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9139505012756345, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.6501766007888365, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8898605810080875, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6719770692342861, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7648474546073467, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.48565167440130885, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6462832283608231, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5773791806076933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0931965379339852, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.011217589572804165, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5425680195727737, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.417470753029774, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8898605810080875, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5934554150638611, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2581536118015415, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5204934553836895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.627356182937038, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.032301672589493124, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.521695298769365, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.011217589572804165, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.801664603686269, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.715783078738761, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9823297747626105, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3488964231797518, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2581536118015415, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.145149119316832, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.627356182937038, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5773791806076933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6683997210311508, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.011217589572804165, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.208037305231879, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.216502590131819, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1672385848761486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.095321798157003, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2581536118015415, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5204934553836895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6462832283608231, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8292431354433883, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.196470155181271, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7455860045110616, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4487762707505687, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.715783078738761, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8898605810080875, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.315613477967898, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2581536118015415, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6003177526756747, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14742680463825808, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7903739357014465, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.726705457467956, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.011217589572804165, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.801664603686269, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.715783078738761, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9823297747626105, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7125908052720338, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5103463915365269, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5204934553836895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3397675935370611, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5773791806076933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.196470155181271, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.011217589572804165, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.801664603686269, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.715783078738761, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.739430445741358, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9763259534135068, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20099372183542108, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5204934553836895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.627356182937038, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5871449436357872, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9273435242984509, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4617185368594009, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.801664603686269, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.715783078738761, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.195840959698431, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.095321798157003, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7648474546073467, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5204934553836895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05728454629786944, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.130455940226053, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.196470155181271, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.011217589572804165, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.801664603686269, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.715783078738761, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9823297747626105, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3488964231797518, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5827251333814443, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5204934553836895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.867671215524692, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5773791806076933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.196470155181271, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.11273167480431115, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4189514273855393, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.6501766007888365, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8898605810080875, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6790353050717435, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.120299572710806, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6003177526756747, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4644690004610349, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5773791806076933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3022259324937351, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.02084497505815352, enabled: true}
  - id: 9980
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
      - {innovation: 0, source: 0, target: 5, weight: 1.4580363102344625, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.715783078738761, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5892011760005866, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3488964231797518, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6302502365970384, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4039917632968173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6462832283608231, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5773791806076933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.196470155181271, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.02084497505815352, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4189514273855393, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.715783078738761, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8898605810080875, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.315613477967898, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1450039313337084, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6003177526756747, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4644690004610349, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5773791806076933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.196470155181271, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.011217589572804165, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.801664603686269, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.715783078738761, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9823297747626105, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9205661419080633, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5103463915365269, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5736520348951003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.627356182937038, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3463464396504381, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.196470155181271, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.11273167480431115, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8284736583181246, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.715783078738761, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8898605810080875, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.315613477967898, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.34665002767443953, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6003177526756747, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.18826108864607088, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5773791806076933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9156333548453082, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.011217589572804165, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4189514273855393, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.3818025728350625, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8898605810080875, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3488964231797518, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2581536118015415, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5204934553836895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.627356182937038, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5773791806076933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.196470155181271, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1210589920998717, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.05661111501963223, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.715783078738761, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1672385848761486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.095321798157003, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4249395270129064, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5204934553836895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.89894132546455, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6104685674130637, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8210453876238224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.11459339326838039, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.801664603686269, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.6501766007888365, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.1446149620731148, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.780077051857724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2581536118015415, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.48565167440130885, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6462832283608231, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4980455550673335, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.118082709560733, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7218129658505963, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2681714666116731, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.715783078738761, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1672385848761486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.095321798157003, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7648474546073467, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3626879371591618, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4644690004610349, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7724765182672153, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.196470155181271, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.011217589572804165, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8491603395772218, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.715783078738761, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1672385848761486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.3707345327303218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7648474546073467, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5204934553836895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5114289594165896, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7724765182672153, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9123565345625858, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.011217589572804165, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.801664603686269, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.53017224523771, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8898605810080875, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.095321798157003, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.502071498768033, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2449353426905043, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2732295305851361, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.23633628334380496, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3331555356322737, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.011217589572804165, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.801664603686269, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.715783078738761, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9823297747626105, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3488964231797518, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5103463915365269, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5204934553836895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.627356182937038, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5773791806076933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.196470155181271, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.011217589572804165, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.801664603686269, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.325602860138575, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8898605810080875, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.315613477967898, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2581536118015415, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6003177526756747, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4644690004610349, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5773791806076933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.196470155181271, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.011217589572804165, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0397869926739833, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.715783078738761, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8898605810080875, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.315613477967898, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5103463915365269, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5204934553836895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4644690004610349, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5773791806076933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5623403922422883, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.011217589572804165, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6339104097323386, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.715783078738761, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9823297747626105, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.15126387750561898, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5103463915365269, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3695214568034872, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.627356182937038, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5773791806076933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.196470155181271, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08867981039513032, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4189514273855393, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.6501766007888365, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8898605810080875, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.780077051857724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.563992380573207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.48565167440130885, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08285052490411904, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5374750858908215, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.196470155181271, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.07893627086473229, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7356065287949873, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.6501766007888365, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8898605810080875, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.780077051857724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5103463915365269, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.48565167440130885, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6462832283608231, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5773791806076933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7186417067565363, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.02084497505815352, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4189514273855393, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.9980836478199118, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8898605810080875, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.780077051857724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4249395270129064, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6003177526756747, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4644690004610349, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5773791806076933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5138955415098769, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.011217589572804165, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.054915007546411, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.3752782900921225, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8898605810080875, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3749578609342574, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2581536118015415, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6003177526756747, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4644690004610349, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5773791806076933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08150753816551304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.011217589572804165, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.801664603686269, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.678746878202972, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5772458277017587, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.780077051857724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2518813248287644, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5204934553836895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25468497548091995, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.41848357555255267, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3795169439402726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5667512036903797, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.801664603686269, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.6501766007888365, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1672385848761486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.095321798157003, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2581536118015415, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5204934553836895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6462832283608231, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7724765182672153, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.196470155181271, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.39794882806342435, enabled: true}
species:
  - id: 23
    best_fitness: 10
    last_improved: 41
    created: 41
    members: [9900, 9901, 9902, 9903, 9904, 9905, 9906, 9907, 9908, 9909, 9910, 9911, 9912, 9913, 9914, 9915, 9916, 9917, 9918, 9919, 9920, 9921, 9922, 9923, 9924, 9925, 9926, 9927, 9928, 9929, 9930, 9931, 9932, 9933, 9934, 9935, 9936, 9937, 9938, 9939, 9940, 9941, 9942, 9943, 9944, 9945, 9946]
    representative:
      id: 9847
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.5911316889258845, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.313292863094219, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.2857399687785747, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.893096403742345, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.47184838592321177, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.17583353989167433, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.4395317116784252, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.501965251329464, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.9656974744071428, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.056188882211349434, enabled: true}
  - id: 29
    best_fitness: 9.360766096205278
    last_improved: 97
    created: 96
    members: [9947, 9948, 9949, 9950, 9951, 9952, 9953, 9954, 9955, 9956, 9957, 9958, 9959, 9960, 9961, 9962, 9963, 9964, 9965, 9966, 9967, 9968, 9969, 9970, 9971, 9972, 9973, 9974, 9975, 9976, 9977, 9978, 9979, 9980, 9981, 9982, 9983, 9984, 9985, 9986, 9987, 9988, 9989, 9990, 9991, 9992, 9993, 9994, 9995, 9996, 9997, 9998, 9999]
    representative:
      id: 9888
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.801664603686269, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -4.715783078738761, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.9823297747626105, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.3207925812092542, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.9761752697357926, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.5204934553836895, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.05193447650928351, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.5773791806076933, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.196470155181271, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.11273167480431115, enabled: true}
champion:
  fitness: 10
  generation: 4
  genome:
    id: 412
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18028364704825606, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.18369658035484693, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.30239514452448635, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1707599758684885, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1392856469096326, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06420546193583898, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8127029405073376, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.728832675387949, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.034080745999908624, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.056188882211349434, enabled: true}
history:
  - [0, 7.222919675142424, 0.10349685086945723, 0.739916565368983, 0, 92, 1, 6, 10, 0]
  - [1, 7.222919675142424, 0.2479400386651788, 0.9964804378320492, 0, 100, 1, 6, 10, 0]
  - [2, 8.021286940143874, 0.5059697930599532, 1.4521839704729111, 0, 281, 1, 6, 10, 0]
  - [3, 8.021286940143874, 0.9571593956348184, 1.877956059207251, 0, 300, 1, 6, 10, 0]
  - [4, 10, 1.6483611522652517, 2.2981888875299346, 0, 412, 1, 6, 10, 0]
  - [5, 10, 1.9247266081138803, 2.635427263203829, 0, 500, 2, 6, 10, 0]
  - [6, 10, 1.7442835064894815, 2.3865286285776537, 0, 600, 1, 6, 10, 0]
  - [7, 10, 2.1740579594470297, 2.6612016026210727, 0, 700, 1, 6, 10, 0]
  - [8, 10, 2.5188004051278328, 2.921987781933243, 0, 800, 1, 6, 10, 0]
  - [9, 10, 1.6854272390817686, 2.3911447922028355, 0, 900, 2, 6, 10, 0]
  - [10, 10, 2.5678543192998906, 3.056371835646412, 0, 1000, 1, 6, 10, 0]
  - [11, 10, 2.3160906647223296, 2.8889911688479986, 0, 1100, 2, 6, 10, 0]
  - [12, 10, 2.6021054775477723, 3.002707567488026, 0, 1200, 1, 6, 10, 0]
  - [13, 10, 2.8019020735141744, 3.030248001798096, 0, 1300, 3, 6, 10, 0]
  - [14, 10, 3.0376087261859714, 3.2374261925720766, 0, 1400, 1, 6, 10, 0]
  - [15, 10, 2.2565277161406057, 2.637118805048646, 0, 1500, 2, 6, 10, 0]
  - [16, 10, 2.4502521842723364, 2.666960366891951, 0, 1600, 3, 6, 10, 0]
  - [17, 10, 2.286357987288251, 2.5504797590249932, 0, 1700, 2, 6, 10, 0]
  - [18, 10, 2.3208934656061984, 2.5988333339750906, 0, 1800, 3, 6, 10, 0]
  - [19, 10, 2.6306655760241022, 2.7614967965031583, 0, 1900, 2, 6, 10, 0]
  - [20, 10, 2.9944200378649737, 3.0898520810150325, 0, 2000, 2, 6, 10.01, 0.01]
  - [21, 10, 3.299709752707433, 3.170831163720675, 0, 2100, 2, 6, 10, 0]
  - [22, 10, 2.869808110557177, 2.914527481641468, 0, 2200, 3, 6, 10, 0]
  - [23, 10, 2.209746465534794, 2.486871707772547, 0, 2300, 2, 6, 10, 0]
  - [24, 10, 2.6564989854491325, 2.7767713084823216, 0, 2400, 5, 6, 10, 0]
  - [25, 10, 3.164030599367693, 3.3457431163108637, 0, 2500, 2, 6, 10, 0]
  - [26, 10, 2.58916451137871, 2.916997372211829, 0, 2600, 3, 6, 10, 0]
  - [27, 10, 2.858873375261378, 3.0824488887771855, 0, 2700, 3, 6, 10, 0]
  - [28, 10, 2.554332703504669, 2.959107452625539, 0, 2800, 4, 6, 10.01, 0.01]
  - [29, 10, 2.233740303648341, 2.902109740073294, 0, 2900, 4, 6, 9.98, 0.01]
  - [30, 10, 2.2863338063598366, 3.00109391420715, 0, 3000, 3, 6, 10, 0]
  - [31, 10, 2.997139186020157, 3.546835589507974, 0, 3100, 4, 6, 10, 0]
  - [32, 10, 2.2686402851651972, 2.858474381934261, 0, 3200, 4, 6, 10, 0]
  - [33, 10, 1.6394056552198284, 2.1438359725550806, 0, 3300, 5, 6, 10, 0]
  - [34, 10, 2.5511632135294446, 2.4676646215498743, 0, 3400, 4, 6, 10, 0]
  - [35, 10, 2.5935718908331302, 2.881253716265292, 0, 3500, 2, 6, 10, 0]
  - [36, 10, 2.6156119390419814, 2.877975538817121, 0, 3600, 2, 6, 10, 0]
  - [37, 10, 2.3659715460894652, 2.580965164313505, 0, 3700, 3, 6, 10, 0]
  - [38, 10, 2.2924776457953318, 2.5763514430629244, 0, 3800, 2, 6, 10, 0]
  - [39, 10, 2.269186684131086, 2.58343718041071, 0, 3900, 3, 6, 10, 0]
  - [40, 10, 2.226369503735134, 2.0668684268472175, 0, 4000, 2, 6, 10, 0]
  - [41, 10, 2.272668252895916, 2.3196873071695663, 0, 4100, 3, 6, 10.01, 0.01]
  - [42, 10, 2.5030358088832947, 3.1487328927475366, 0, 4224, 2, 6, 10, 0]
  - [43, 10, 3.2389376194085666, 3.725772347277883, 0, 4300, 1, 6, 10, 0]
  - [44, 10, 3.072312926552871, 3.558590415983079, 0, 4400, 1, 6, 10, 0]
  - [45, 10, 3.4401539914651624, 3.844009708264796, 0, 4500, 1, 6, 10, 0]
  - [46, 10, 2.821560632133274, 3.5291467802255743, 0, 4600, 1, 6, 10, 0]
  - [47, 10, 2.532968332576177, 3.2069185292026083, 0, 4700, 1, 6, 10, 0]
  - [48, 10, 3.021345293018848, 3.6614335322444753, 0, 4800, 1, 6, 10, 0]
  - [49, 10, 3.473641144211957, 3.7721639555075472, 0, 4900, 1, 6, 10, 0]
  - [50, 10, 2.1422283870537884, 3.206740578365718, 0, 5000, 1, 6, 10, 0]
  - [51, 10, 2.5669721734887077, 3.1553041958076538, 0, 5100, 1, 6, 10, 0]
  - [52, 10, 2.748892928731247, 3.2256483119330976, 0, 5200, 1, 6, 10, 0]
  - [53, 10, 2.4962839785639694, 3.309740200840715, 0, 5300, 1, 6, 10, 0]
  - [54, 10, 2.4860237472415205, 3.2726619128780072, 0, 5400, 1, 6, 10, 0]
  - [55, 10, 2.5015498596114742, 3.1075108737450527, 0, 5500, 1, 6, 10.01, 0.01]
  - [56, 10, 2.358004336795796, 3.0699759365088752, 0, 5600, 1, 6, 10, 0]
  - [57, 10, 2.586570537665868, 3.22734760151391, 0, 5700, 1, 6, 10, 0]
  - [58, 10, 3.0211141385400775, 3.3480494157941205, 0, 5800, 1, 6, 10, 0]
  - [59, 10, 3.4576983238527195, 3.696152928909649, 0, 5900, 1, 6, 10, 0]
  - [60, 10, 3.0577743450892982, 3.411606366920451, 0, 6000, 1, 6, 10, 0]
  - [61, 10, 3.0438523066412997, 3.80292773996763, 0, 6100, 1, 6, 10, 0]
  - [62, 10, 4.361842479233455, 3.8225089881315797, 0, 6200, 1, 6, 10, 0]
  - [63, 10, 3.621693489234662, 4.075497203053563, 0, 6300, 1, 6, 10, 0]
  - [64, 10, 3.430230905943702, 3.915265471352837, 0, 6400, 1, 6, 10, 0]
  - [65, 10, 3.1280923958214744, 3.67345206112769, 0, 6500, 1, 6, 10, 0]
  - [66, 10, 3.1060281641013683, 3.774497824167821, 0, 6600, 1, 6, 10, 0]
  - [67, 10, 3.0060419684672595, 3.2531354709312166, 0, 6700, 1, 6, 10, 0]
  - [68, 10, 3.003044532773653, 3.4414471390972645, 0, 6800, 1, 6, 10, 0]
  - [69, 10, 3.332061004825802, 3.661009281199734, 0, 6900, 1, 6, 10, 0]
  - [70, 10, 3.1716724484406775, 3.6485447036636356, 0, 7000, 1, 6, 10, 0]
  - [71, 10, 3.4489768905256057, 3.587047477168785, 0, 7100, 1, 6, 10, 0]
  - [72, 10, 2.4435609398163294, 2.93485052510865, 0, 7200, 1, 6, 10, 0]
  - [73, 10, 2.4376503148894946, 3.289527034108871, 0, 7300, 1, 6, 10.01, 0.01]
  - [74, 10, 2.5447783514647306, 3.566771066121843, 0, 7400, 1, 6, 10, 0]
  - [75, 10, 3.1692761773329248, 3.5477414457336627, 0, 7500, 1, 6, 10, 0]
  - [76, 10, 3.069693977712621, 3.362553720386212, 0, 7600, 1, 6, 10, 0]
  - [77, 10, 2.5760276225401206, 3.1495542996587838, 0, 7700, 1, 6, 10, 0]
  - [78, 10, 3.142129714682621, 3.667873240554072, 0, 7800, 1, 6, 10, 0]
  - [79, 10, 2.8029382864074592, 3.350902115888934, 0, 7900, 1, 6, 10.01, 0.01]
  - [80, 10, 2.683778976526745, 3.1203000204761997, 0, 8000, 1, 6, 10.01, 0.01]
  - [81, 10, 2.9483825389574663, 3.4510258562795295, 0, 8100, 2, 6, 10, 0]
  - [82, 10, 2.942957838604475, 3.507503317066374, 0, 8200, 1, 6, 10, 0]
  - [83, 10, 2.5614691436438766, 2.8641089202614425, 0, 8300, 1, 6, 10, 0]
  - [84, 10, 1.9818063452647683, 2.5857116576109425, 0, 8400, 1, 6, 10, 0]
  - [85, 10, 2.5089832004699164, 2.8789305616981613, 0, 8500, 1, 6, 10, 0]
  - [86, 10, 2.562630617460956, 2.831176706037383, 0, 8600, 1, 6, 10, 0]
  - [87, 10, 2.468647750704305, 2.9321667626121553, 0, 8700, 1, 6, 10, 0]
  - [88, 10, 2.986415687028217, 3.158658593664736, 0, 8800, 2, 6, 10, 0]
  - [89, 10, 2.0836387682205553, 2.589587406007623, 0, 8900, 3, 6, 10, 0]
  - [90, 10, 2.049281792513696, 2.4810542609478037, 0, 9000, 2, 6, 10, 0]
  - [91, 10, 2.574344143005183, 2.9949590131533257, 0, 9100, 1, 6, 10, 0]
  - [92, 10, 2.6282120060966823, 2.7536174514199883, 0, 9200, 2, 6, 10, 0]
  - [93, 10, 2.987935251307541, 2.9949448863333115, 0, 9300, 2, 6, 10, 0]
  - [94, 10, 3.2711483616169614, 3.204542388002942, 0, 9400, 2, 6, 10, 0]
  - [95, 10, 3.0727451076389993, 3.0345973942474833, 0, 9500, 2, 6, 10, 0]
  - [96, 10, 2.6110778930654845, 2.7730607896083015, 0, 9600, 2, 6, 10, 0]
  - [97, 10, 2.1122057270854584, 2.503658501018508, 0, 9700, 2, 6, 10, 0]
  - [98, 10, 2.313377517904673, 2.789625382270534, 0, 9800, 2, 6, 10, 0]
# checksum fnv1a64 58c9408ab90e782c
