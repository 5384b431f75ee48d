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

rng: 7515094765608107796 11193348613084459648 7781387061865685683 2527170989234164948 4296020402743675681 12206255173246951861 13738366045563712534 14630278878887815126 18378062346934269817 8449349836822542104 8477621149862402672 10747360955235084467 12373274120282871825 1536190908736864788 12882980538737744010 4627797780286376151 13222209351633641067 6480240832227680848 10414022527838261362 964277701259947484 10828667428073289675 16778964292244779584 7729306454165272248 8006251535699007425 8703773161131087694 12091588308750068338 3806255733962417557 15689951466779480442 13061047712177988526 9408186239005790935 6523402146116347887 13745950174753391101 9991562370982524515 8604069762675347026 381182398334987403 17606020204647282890 14203403195396999892 2451287208414775525 17645901310818365935 18234870596013853410 5608283016560462792 4905297146672790659 8828163813619318186 17593003818148631738 788956897614159600 5689723042332658642 9818468553223029263 11281405329101476044 12809544119702748852 4008917948103563588 17561054138151372016 17955240215719551748 7681341414202785254 703153245926345164 164376605374895071 8659482209479435940 6742157518466407988 9572625142357858173 10626653709218332577 7463918366723960020 1972385845425447124 8093011199213524620 17942866486894513672 453132002677709821 13902794980976190949 3640143109541875195 12037461522639388779 3254940060744152125 14012385326445028382 2714560115140755408 18089033601067036445 2085928743915184007 4744168308499918146 11988483120130287155 17938977340611946566 7431456080202859958 7661048751861410599 1995771340763256140 8865317946330748851 6550430835012472076 8604576995973840652 15171621741764395986 15974704278514769069 13876423304027768875 7416908298605176443 2582355755078957038 1480838941196829478 18290873935935885376 4987364963667892126 3704340540475155429 3019438803301758044 9175402226936789622 9554726391793480111 17933309849941372927 14730729328073900601 8783609914871306540 10089127682520879402 7690772533694216200 15655599245925403402 17637151518711873335 7864470925314139287 4608974749229098783 345606938102233683 9821937036157586296 14664836210665770419 15179883328006753892 859326031428905385 14949281515469379071 17934981702994070131 6056335387100444036 8581754944933894236 5444595487782645400 4163956043680750145 17791624258864348443 10878271472926704879 695746814656268293 13174624026252190278 16460208137708947983 4139079435116733789 1607530144493944112 7745201735003734023 10641133701257117088 16175821221971113693 13581353275047114568 114471670271786812 7140805267143834502 10450688669805319989 12924154231845385162 12407004920635494703 17376552259018007016 3695439360369375911 10421137372084079204 4747199053887653950 11991609619746419601 10144296129805319298 4964329334832163374 11154905633886587729 24941858819678726 2510677280296248948 8868717577758904682 4386839085505820079 13451298474038479582 8753945695028476338 10294098725989987296 8757315834633303438 8847026679096525809 6920047232747600434 14115538195505615685 6464374660590479510 4048252790362996950 6896188977828790354 16226748641539245008 479779663848687823 719800848027025190 16366059887852310015 2260480359287492982 3679332323948652212 11163195165084258979 4780590909404142014 14417681329932157565 12277071205867380939 3876785787640505978 4573377632282843381 4986455544937484230 16377086266431191759 1671861437609877017 13490651335953369316 5636947828278931316 12487237867726122078 15680038142990061786 13775690243976374367 15513416709049614018 16225931787124298485 3182556921941080804 14775277792023771039 17801743920845989505 5500769029396772735 15713810177639226369 9197060015253967499 15473011066126943327 5644095926957629380 2757112783862869199 13145560915696138667 60072708530130682 17398313868375895471 7658576560650590419 1907330860594725786 7679585015191162368 8149761696557896349 13014591355874270231 17032209535630296935 17420846269651746971 8701849989938988674 3962205487073533677 3069941352494882249 4482420375671615451 10178681234950218953 8596525205915771123 5607928219883258574 4845799999734446386 6822602986553103532 4417302855274709955 17311920807619019384 15759253725412319921 17487692760356790349 6544562680708891891 8610403291104497165 14846044084915601800 5039828858453554424 5867753712264450118 13051524694821067938 9263253038529625748 10221991179207539099 3437065446001245723 8137042474520901762 1788087992561744836 17716699163670257777 10407716215259863627 5033067367052223550 11299079669326847890 8998488541399094450 3952087219901373382 14959906763190596949 14943317333189054851 1868823998256533006 6858986099265363366 10321914194589303437 13616208758647940078 3233278180679757389 5821943458067649407 4833759994352733658 17111840034384771539 11885803107138552614 720086815601029570 10721755932143443577 12428198905825129311 12018225025574848946 15190955536198087304 4960511289195106122 17911451006949498677 7104517060722277518 6095037943328771084 15705600975731615271 7049228259348998151 3115047188196055213 14020123938522539936 8985976088350661760 1438359773319230371 4428722154037656340 1363499066786181293 5366598253222079266 1738892479045053353 9685491063342199636 4237983491604747540 13007227803157125900 9504572814031517511 6080398584704630119 13211878144666551874 996657377370488316 7053451871071944699 9882729515121746068 2739391131887342048 15878762150114463010 12357230950159268590 1677955506070276329 3134424109608029154 11194352849900752410 5621468372048013710 5877746591468072041 2013118992256649305 1173851683114445154 13824857350705236959 8516641930723175752 2866430367453265228 7072098762909656983 8338305924359060651 14882425644237559211 4677426646706316217 3827459918807360931 5356346028978049945 14679661719422168889 11844753769564557026 5519594342451614979 14138118060931993111 17149700248036030197 16957757561285247184 12375173335054664208 2774402120609364095 16571911911182862946 4766121694266616233 6942159581632238749 1340872917258804509 15036094768895718385 14164226132163297854 8872651795874256729 16939042104722830527 4242023821887091572 11322916861840032823 9610869237369209980 16474050331161648509 12838410074735266411 6434836625107591487 16199439208865744677 10719195143457987450 13141213874464700632 4941864001652366101 9230815079124078351 15697294846932127548 2893735413550079062 17716640160578696105 4433359733787268890 4219973012565257980 181
next_genome_id: 10100
next_species_id: 33
threshold: 6
innovations:
  next_node: 13
  next_innovation: 22
  connections: [[0, 5, 0], [0, 6, 5], [0, 10, 16], [1, 5, 1], [1, 6, 6], [1, 8, 12], [2, 5, 2], [2, 6, 7], [2, 7, 10], [2, 9, 14], [3, 5, 3], [3, 6, 8], [3, 12, 20], [4, 5, 4], [4, 6, 9], [4, 11, 18], [7, 5, 11], [8, 6, 13], [9, 6, 15], [10, 6, 17], [11, 6, 19], [12, 5, 21]]
  splits: [[0, 6, 10], [1, 6, 8], [2, 5, 7], [2, 6, 9], [3, 5, 12], [4, 6, 11]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6634445231680239, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.14291164857305036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9313772102684034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3834341036254465, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3193548621793627, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0822451061166607, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.056933002027083957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6349106144996493, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9137371987323244, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.37028625402012183, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5568992548244935, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.14796163349436386, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9313772102684034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8510436678313045, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.41537648241323044, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.4256605851360113, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.299012762528272, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6287960275188813, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9137371987323244, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.266303705908268, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6634445231680239, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9963806926210796, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03165424962837726, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.601774525250377, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.22272781921498624, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.9101722529976066, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4255910391842836, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0153528589044445, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2942778978478884, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8319685924892687, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.38342551884307696, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.14291164857305036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.075003135198777, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3834341036254465, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.020124143824488017, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7643594287008277, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7678186237108956, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2835553906497563, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9137371987323244, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11436016719041353, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.38342551884307696, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4747044043749509, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.075003135198777, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3834341036254465, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.41537648241323044, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7643594287008277, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7678186237108956, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.321570126276878, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3153462792862893, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11436016719041353, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6634445231680239, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.027110290151897587, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6926541973293932, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2254700632501836, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.22272781921498624, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.9101722529976066, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2558992412096637, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0633035670683046, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.520644705992303, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2247077972079405, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6634445231680239, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7488404506016229, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.23489202711960844, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.27097636213570075, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3624541587606704, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.17740457593142406, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.29929286695045926, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3408747648261206, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1585873967878435, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.22604507013122205, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9774578749629956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7353821659627637, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9313772102684034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.772889767815046, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2585555205397996, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7500295832872814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8909816914546964, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2290997738209148, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9217017456713688, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5187223674668743, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.882567758789218, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0234654839509973, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9313772102684034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0275629020931971, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.727531129013234, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2729080035604237, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.21099518995789826, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4290214957507428, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.11746057180721156, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3783272190916462, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0308202148949608, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1217635830935238, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03165424962837726, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6491128748863062, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.41537648241323044, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.070224199511103, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.299012762528272, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6287960275188813, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8501807094779354, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.266303705908268, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.37036345745117355, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4747044043749509, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.075003135198777, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4514285238212241, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.41537648241323044, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4934922692331587, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7678186237108956, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.321570126276878, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.637420582440879, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11436016719041353, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4512313592613617, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7488404506016229, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9313772102684034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.27097636213570075, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7152231393341577, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3643210828740866, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.29929286695045926, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1559143320646414, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.285078582854249, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1601424967595707, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3309461895654264, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.14291164857305036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9313772102684034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4278942376361956, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.440572881656654, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5570309212346181, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.056933002027083957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5726389229273592, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3775200317072418, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2609167759535305, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0546767893941843, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.46045395224445473, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0375971475177177, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9487705865780178, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.37230287414072033, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8471042570863865, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.056933002027083957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.05354558606563464, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14357852407478733, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5187223674668743, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5852162843075333, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.46045395224445473, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35886309218126117, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.775981996316037, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.37230287414072033, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.39206568665618313, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.056933002027083957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7178331844376339, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9933317944362619, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7876525647549206, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5717060888370538, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3042360510778974, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3365487279502928, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.10365871553424416, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.727531129013234, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.39206568665618313, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 1.0164375004294217, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8816594384579225, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9154449206648984, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6109354483778918, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.09025942006070364, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3800434506687926, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35886309218126117, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8803314519298095, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5925653564929425, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1733995445687668, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.6115323863060872, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.33617473209229953, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5851814571102746, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.266303705908268, enabled: true}
  - id: 10017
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
      - {innovation: 0, source: 0, target: 5, weight: 0.28156149832704824, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1217635830935238, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03165424962837726, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.33910327621834474, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.41537648241323044, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.070224199511103, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.5613513472579498, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5310810198907663, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8501807094779354, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.266303705908268, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.810212767961953, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2601132014350362, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9313772102684034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.141152931617894, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.727531129013234, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5309291744315807, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.21099518995789826, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2290997738209148, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6231754938307277, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11436016719041353, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.28156149832704824, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.42056239580253485, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15340068575505195, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.33910327621834474, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5353831920686274, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2729080035604237, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.5613513472579498, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.33617473209229953, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.209472480015872, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9876042196450339, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.611044888092868, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.14796163349436386, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7151890613853359, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8803314519298095, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.43372207437830446, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.823192347639343, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.299012762528272, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7166625131051323, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9137371987323244, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.151258485293035, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9149601747849404, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.14291164857305036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2718516069438803, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.031012500343890748, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.458563139848551, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8510327446485619, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.48781851315076796, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8821010929984695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5469618886753431, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2609167759535305, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8703307529529017, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9121926798114173, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9313772102684034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3834341036254465, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.61535894475572, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.39206568665618313, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.022674522180630485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8816594384579225, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.35651602485519196, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.37028625402012183, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8082187417414679, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7486267477971509, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0375971475177177, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9487705865780178, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.37230287414072033, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9263701263058273, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.056933002027083957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6349106144996493, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7072073485799861, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5187223674668743, enabled: true}
  - id: 10024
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
      - {innovation: 0, source: 0, target: 5, weight: 0.863207338337012, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.32718729094231047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9313772102684034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.33910327621834474, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2606127415269919, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2729080035604237, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.056933002027083957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6349106144996493, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.706201182490375, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9876042196450339, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4512313592613617, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.027110290151897587, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9313772102684034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.576209109308053, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7152231393341577, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.532996221263992, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 1.2558992412096637, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6349106144996493, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.528886777635941, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1601424967595707, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6634445231680239, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7488404506016229, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7575088280695284, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.280976406164612, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2044116917005478, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.029128574434142185, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.29929286695045926, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1559143320646414, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1585873967878435, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.662822558149789, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9774578749629956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.43862144461713104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9313772102684034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5539495837146626, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.11717218832907869, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2043450986689066, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.007189870170597384, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6648095825104442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1691358087730499, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5187223674668743, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0308202148949608, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3800434506687926, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3530948026799041, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.031012500343890748, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5353831920686274, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6577051566534722, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.48781851315076796, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8821010929984695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1269589528698847, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.022719341917644242, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.882567758789218, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9299952034129928, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.43777897767416507, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.576209109308053, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18895697376536036, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.537073220704166, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.299012762528272, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5442635992899975, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07364755293848485, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.151258485293035, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9967480330451939, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.331074388071549, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.609299816505069, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5539495837146626, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.13427650299233018, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.9109010866831926, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7678186237108956, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2290997738209148, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5858107741207134, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5934841208653192, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2350805814144241, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5011880264367629, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6782277729154081, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.654722823168747, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3193548621793627, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0822451061166607, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.056933002027083957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.045549102215062, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9137371987323244, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.37028625402012183, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9149601747849404, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1518298525617607, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9313772102684034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4278942376361956, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8260605626810505, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8510327446485619, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.056933002027083957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5726389229273592, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5469618886753431, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.003618077022487065, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6634445231680239, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9110166629824279, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0375971475177177, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9487705865780178, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.37230287414072033, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.836266172142338, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26326239481373653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9320376665414962, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.296360167091059, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5187223674668743, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8006405328528824, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0234654839509973, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3388936731190701, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3834341036254465, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.40874293239646764, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6577051566534722, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.48781851315076796, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5312637800624005, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7326292036303186, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8520457032030397, enabled: true}
  - id: 10035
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
      - {innovation: 0, source: 0, target: 5, weight: 1.0308202148949608, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.13006188214606995, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.25234452870258123, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.031012500343890748, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5353831920686274, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1733995445687668, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.6115323863060872, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8821010929984695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.706201182490375, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.266303705908268, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1211755078642631, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.02558104415238749, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.43777897767416507, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5539495837146626, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4257183949014351, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.9109010866831926, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.21906794990214823, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9676919891738862, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6231754938307277, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.151258485293035, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6634445231680239, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17026834290290402, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9313772102684034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0271887837147133, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.22272781921498624, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.9101722529976066, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2558992412096637, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6349106144996493, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7835316499702654, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2247077972079405, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4512313592613617, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9933807170303326, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.43777897767416507, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0275629020931971, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7152231393341577, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.5321440792847705, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.299012762528272, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5442635992899975, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07364755293848485, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1601424967595707, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4512313592613617, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.11368884873958207, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3827608076801984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.41591308737947097, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7152231393341577, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.5321440792847705, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.21099518995789826, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5238954097768136, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9137371987323244, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11436016719041353, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.810212767961953, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0297424671988833, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03165424962837726, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.576209109308053, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.727531129013234, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.433099947679562, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.21099518995789826, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3327355884146557, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9221873028375798, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11436016719041353, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8703307529529017, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3042360510778974, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.015259971804492567, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.39815509764065793, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2411597665601145, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9246298381092776, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.056933002027083957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6349106144996493, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9754499361247659, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3911916566096152, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8703307529529017, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.027110290151897587, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35886309218126117, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.10365871553424416, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.22272781921498624, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.39206568665618313, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 1.2558992412096637, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6349106144996493, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.223383528505141, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6109354483778918, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5717060888370538, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20882467352177345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.139480199226162, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1751399831656484, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9147930412114611, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.23463830161414967, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.601930133515396, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.035154883154044025, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.105659836192699, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.29480578090172016, enabled: true}
  - id: 10044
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
      - {innovation: 0, source: 0, target: 5, weight: 0.8221275401124319, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.32718729094231047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6303192107851596, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.33910327621834474, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.22272781921498624, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.9101722529976066, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6677239487818242, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6349106144996493, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.166633540821874, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2247077972079405, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8703307529529017, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.569832237031571, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35886309218126117, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.10365871553424416, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.34233598287139644, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.39206568665618313, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.9076114934599403, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8816594384579225, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9154449206648984, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6109354483778918, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0308202148949608, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.43862144461713104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3388936731190701, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.031012500343890748, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8694626331207298, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.070224199511103, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.299012762528272, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.303212072900143, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1269589528698847, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.266303705908268, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6634445231680239, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.14291164857305036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9313772102684034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3834341036254465, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.561138091184022, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.433099947679562, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.21099518995789826, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6349106144996493, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.105659836192699, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11436016719041353, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6634445231680239, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.14291164857305036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9313772102684034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.438123636014207, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8260605626810505, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5330254160649238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2558992412096637, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5726389229273592, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5469618886753431, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2609167759535305, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8703307529529017, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.14796163349436386, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9125846678004398, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.576209109308053, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.61535894475572, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.39206568665618313, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.022674522180630485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8816594384579225, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9154449206648984, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6109354483778918, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.14240605178935, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1527012142901472, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03165424962837726, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6491128748863062, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5223943049961643, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2043450986689066, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.21099518995789826, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6648095825104442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2344758801058795, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0555948478820376, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6634445231680239, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20882467352177345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.609299816505069, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.31935910007512486, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3193548621793627, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5241121984599639, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7678186237108956, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6648095825104442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3497717909449064, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2302373632507615, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.09025942006070364, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.283116235740353, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9934716666739123, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8803314519298095, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.41537648241323044, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7643594287008277, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7678186237108956, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.43390372473410166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.290630575571059, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.151258485293035, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.810212767961953, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4766105646122233, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.075003135198777, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.576209109308053, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.41537648241323044, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.433099947679562, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.7394075763021262, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5238954097768136, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.105659836192699, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11436016719041353, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1363917984497527, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.027110290151897587, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35886309218126117, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8803314519298095, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.22272781921498624, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.9101722529976066, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 1.2558992412096637, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6349106144996493, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2942778978478884, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.151258485293035, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8703307529529017, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.14796163349436386, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.29757871770040417, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5128899837392289, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.61535894475572, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.5321440792847705, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.299012762528272, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.293853952272049, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9137371987323244, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6109354483778918, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9774578749629956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.32718729094231047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9313772102684034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9101058979696022, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6925699593746419, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2729080035604237, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5613513472579498, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4199485947722832, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.706201182490375, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5187223674668743, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0308202148949608, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1217635830935238, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.201111264441528, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.619945995210181, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.41537648241323044, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.9109010866831926, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.299012762528272, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5782395883227802, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5858107741207134, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5934841208653192, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9149601747849404, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.14291164857305036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9313772102684034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4278942376361956, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8260605626810505, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8510327446485619, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.056933002027083957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5726389229273592, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5469618886753431, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2609167759535305, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.08362574756423113, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2574300126167024, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.075003135198777, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3834341036254465, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.727531129013234, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.23463830161414967, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.30667011234875763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.035154883154044025, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.987745682392031, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.29480578090172016, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.38342551884307696, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4747044043749509, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3388936731190701, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.034085781078865784, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5353831920686274, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5320073033515738, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7678186237108956, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.321570126276878, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.987745682392031, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9375681583770832, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9774578749629956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.43862144461713104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9313772102684034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.27097636213570075, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.11717218832907869, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7500295832872814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4081159600935379, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2935904409954566, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5602436883422088, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11369737658089829, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4512313592613617, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.14796163349436386, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9313772102684034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.34134396558968066, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7152231393341577, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.5321440792847705, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.16320115487041348, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6892921647406114, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9137371987323244, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1601424967595707, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0308202148949608, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1217635830935238, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03165424962837726, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6491128748863062, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.41537648241323044, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.070224199511103, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.299012762528272, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6287960275188813, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8501807094779354, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.266303705908268, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.39416623023444225, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0234654839509973, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9313772102684034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.438123636014207, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.22272781921498624, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.9101722529976066, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 1.2558992412096637, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.18640699674452899, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5858107741207134, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7433678655260518, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13804073253905397, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.32718729094231047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6056139686624777, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6070568297396335, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4395140398435043, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2729080035604237, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.299012762528272, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.43390372473410166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5851814571102746, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.151258485293035, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6659514057722851, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.46045395224445473, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0375971475177177, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3834341036254465, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.570607021137717, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.15748618633999517, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.056933002027083957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15870047929583153, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.49983899410260496, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.29480578090172016, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.214864212319474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4661903120133315, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.022568395857712087, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3834341036254465, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3193548621793627, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.9109010866831926, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.7562102225750695, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5312637800624005, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4723116472671647, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.253977676538209, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9149601747849404, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1217635830935238, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9313772102684034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4278942376361956, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.06169863026861355, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.070224199511103, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.056933002027083957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6287960275188813, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5469618886753431, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0638682320849766, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.882567758789218, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0234654839509973, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.43777897767416507, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2517284377004203, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.727531129013234, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.4925588583757183, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.9871032723801247, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5442635992899975, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12001941477798089, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.151258485293035, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6634445231680239, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20882467352177345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9030657596779513, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7419112847466045, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3193548621793627, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2259342936459232, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.2778416811465312, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6648095825104442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1691358087730499, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5187223674668743, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0308202148949608, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3800434506687926, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.43777897767416507, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9523895599368135, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6635790223463326, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1733995445687668, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.21099518995789826, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.43816221938165145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8501807094779354, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2838449063399412, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9149601747849404, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0021481645422242734, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35886309218126117, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8803314519298095, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8260605626810505, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8510327446485619, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.2515019296269526, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5726389229273592, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5469618886753431, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2609167759535305, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6634445231680239, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.14291164857305036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9170446648166563, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3834341036254465, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3193548621793627, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5993119558410458, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.020825721519456858, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6349106144996493, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8275269514685968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.37028625402012183, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4512313592613617, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20882467352177345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9313772102684034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.041158097260232285, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5678255401976231, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2043450986689066, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.299012762528272, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.293853952272049, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9137371987323244, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5187223674668743, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6785856012656983, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1217635830935238, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5299008819953952, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.3583815353430637, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.41537648241323044, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.9431067013512404, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.9700428650499304, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.4394829009152224, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8501807094779354, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.010536799528959417, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8006405328528824, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.693322939585695, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6573731062689665, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.031012500343890748, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3193548621793627, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1733995445687668, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.6887421292104693, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.40822749709956835, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5858107741207134, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7799453293415315, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6634445231680239, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.46005073846922495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03165424962837726, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.49399869974327143, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4673627405219431, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.433099947679562, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.21099518995789826, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6648095825104442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1691358087730499, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5187223674668743, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5679084342565561, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.14291164857305036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9313772102684034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3834341036254465, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.727531129013234, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.23463830161414967, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.056933002027083957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.035154883154044025, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9137371987323244, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.29480578090172016, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7407886844233709, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6296638286806926, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35886309218126117, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.10365871553424416, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47657896789009735, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.39206568665618313, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.21099518995789826, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8816594384579225, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4445733528761369, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8556609240639044, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.28156149832704824, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.32718729094231047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9313772102684034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.33910327621834474, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5353831920686274, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2729080035604237, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5613513472579498, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8821010929984695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.706201182490375, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9876042196450339, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.38830692197465827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20882467352177345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.43777897767416507, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8507406555887536, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3193548621793627, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.5321440792847705, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.21099518995789826, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.293853952272049, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1691358087730499, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5187223674668743, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4512313592613617, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.43862144461713104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9313772102684034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.576209109308053, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.11717218832907869, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.5321440792847705, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.299012762528272, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1087862624218543, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9137371987323244, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5187223674668743, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.10871419726026132, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0234654839509973, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0375971475177177, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9487705865780178, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.727531129013234, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.9109010866831926, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.056933002027083957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6349106144996493, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3739187108668259, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5187223674668743, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2900869443827367, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7488404506016229, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.43915033943020076, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2985640814478455, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.61535894475572, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.39206568665618313, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.022674522180630485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.001143456094059, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9154449206648984, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6109354483778918, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6634445231680239, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.027110290151897587, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9313772102684034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5085948967418685, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.22272781921498624, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2729080035604237, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2558992412096637, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6349106144996493, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2942778978478884, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9876042196450339, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6634445231680239, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20882467352177345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.609299816505069, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.43944420929621797, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4583983564002565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.33965057288329, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.6821157055983209, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6648095825104442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5858107741207134, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5187223674668743, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6634445231680239, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.027110290151897587, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9313772102684034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07589397848116786, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.22272781921498624, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.9101722529976066, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.056933002027083957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6349106144996493, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9137371987323244, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2247077972079405, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6634445231680239, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.29779191031836255, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03165424962837726, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.43246204372534214, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.727531129013234, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.477820187660254, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.056933002027083957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6349106144996493, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.112620246221505, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.09731664991068673, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8006405328528824, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5899875435386661, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.609299816505069, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3834341036254465, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8260605626810505, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4911971819254546, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.7678186237108956, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2918420667750823, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4195856491794897, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3625054217762769, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.37809286964282773, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6388895062419702, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5556067629799744, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.031012500343890748, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5353831920686274, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6577051566534722, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.34412411246675034, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8821010929984695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9978118602185648, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.022719341917644242, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.28156149832704824, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20882467352177345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3365487279502928, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.33910327621834474, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.727531129013234, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1661515825027089, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.5613513472579498, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.035154883154044025, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.105659836192699, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.06384687087857893, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9508118846737357, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.10294621346769817, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5499355762975316, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.438123636014207, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.22272781921498624, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.9101722529976066, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5911587802720613, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7408023214117447, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2942778978478884, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2028718143879764, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9149601747849404, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1902462360793027, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9313772102684034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1466167507145385, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.37230287414072033, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9263701263058273, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.056933002027083957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8100161839486902, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0498155867953742, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2609167759535305, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6634445231680239, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.46045395224445473, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0375971475177177, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.212721158110583, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.37230287414072033, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9263701263058273, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.056933002027083957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3800595878211352, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9220809633698177, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.09528264351038129, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.37809286964282773, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.43862144461713104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3388936731190701, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.031012500343890748, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5353831920686274, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07694219173494088, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5727950156663733, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8821010929984695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1269589528698847, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.022719341917644242, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.26381482643615195, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0297424671988833, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03165424962837726, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6065413219249467, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.727531129013234, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6703894737840033, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.7678186237108956, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.920593240069006, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.987745682392031, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11436016719041353, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6603031516333833, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7847243374378584, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0375971475177177, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.32240507197852136, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.570607021137717, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.15748618633999517, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.056933002027083957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15870047929583153, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.49983899410260496, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6525806681521229, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6634445231680239, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.027110290151897587, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5743940422035355, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.438123636014207, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.61535894475572, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.39206568665618313, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 1.2558992412096637, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.018779750209182433, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9154449206648984, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7405017627930746, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13068528370139076, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4747044043749509, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.075003135198777, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4278942376361956, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.06819922358354186, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.008232304882671, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5251938041177753, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.321570126276878, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.987745682392031, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11436016719041353, enabled: true}
species:
  - id: 0
    best_fitness: 0.1646096561288131
    last_improved: 84
    created: 0
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9923
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.7202132388282352, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.08202668894902407, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.9313772102684034, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.33910327621834474, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.160193638842806, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.8151504884986358, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.24438718042977903, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.19155762037917734, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.5835183626629645, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.5934841208653192, enabled: true}
champion:
  fitness: 0.1646096561288131
  generation: 84
  genome:
    id: 8419
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6634445231680239, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.14291164857305036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9313772102684034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3834341036254465, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3193548621793627, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0822451061166607, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.056933002027083957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6349106144996493, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9137371987323244, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.37028625402012183, enabled: true}
history:
  - [0, 0, 0, 0, 0, 0, 1, 6, 10, 0]
  - [1, 5.695707769244751e-58, 5.695707769244751e-60, 5.667157675829111e-59, 0, 135, 1, 6, 10, 0]
  - [2, 4.1500909695103754e-16, 4.1500909695103755e-18, 4.129288377512456e-17, 0, 235, 1, 6, 10, 0]
  - [3, 4.1500909695103754e-16, 4.1500909695103755e-18, 4.1292883775124566e-17, 0, 300, 1, 6, 10, 0]
  - [4, 4.1500909695103754e-16, 4.1500909695103755e-18, 4.1292883775124566e-17, 0, 400, 1, 6, 10, 0]
  - [5, 4.1500909695103754e-16, 4.1500909695103755e-18, 4.1292883775124566e-17, 0, 500, 1, 6, 10, 0]
  - [6, 4.1500909695103754e-16, 4.150090981314539e-18, 4.129288377393826e-17, 0, 600, 1, 6, 10, 0]
  - [7, 4.1500909695103754e-16, 4.1500909695103755e-18, 4.1292883775124566e-17, 0, 700, 1, 6, 10, 0]
  - [8, 4.1500909695103754e-16, 4.1500909695103755e-18, 4.1292883775124566e-17, 0, 800, 2, 6, 10, 0]
  - [9, 4.1500909695103754e-16, 4.1500909695103755e-18, 4.1292883775124566e-17, 0, 900, 2, 6, 10, 0]
  - [10, 4.1500909695103754e-16, 4.1500909695103755e-18, 4.1292883775124566e-17, 0, 1000, 2, 6, 10, 0]
  - [11, 4.1500909695103754e-16, 4.1500909695103755e-18, 4.1292883775124566e-17, 0, 1100, 2, 6, 10, 0]
  - [12, 4.1500909695103754e-16, 4.1500909695103755e-18, 4.1292883775124566e-17, 0, 1200, 1, 6, 10, 0]
  - [13, 4.1500909695103754e-16, 4.1500909695103755e-18, 4.1292883775124566e-17, 0, 1300, 2, 6, 10.01, 0.01]
  - [14, 4.1500909695103754e-16, 4.1500909695103755e-18, 4.1292883775124566e-17, 0, 1400, 1, 6, 10, 0]
  - [15, 4.1500909695103754e-16, 4.1500909695103755e-18, 4.1292883775124566e-17, 0, 1500, 2, 6, 10, 0]
  - [16, 4.1500909695103754e-16, 4.1500909695103755e-18, 4.1292883775124566e-17, 0, 1600, 2, 6, 10, 0]
  - [17, 4.1500909695103754e-16, 4.1500909695103755e-18, 4.1292883775124566e-17, 0, 1700, 2, 6, 10.01, 0.01]
  - [18, 4.1500909695103754e-16, 4.1500909695103755e-18, 4.1292883775124566e-17, 0, 1800, 2, 6, 10.01, 0.01]
  - [19, 4.1500909695103754e-16, 4.1500909695103755e-18, 4.1292883775124566e-17, 0, 1900, 2, 6, 10, 0]
  - [20, 4.1500909695103754e-16, 4.1500909695103755e-18, 4.1292883775124566e-17, 0, 2000, 2, 6, 10, 0]
  - [21, 4.1500909695103754e-16, 4.1500909695103755e-18, 4.1292883775124566e-17, 0, 2100, 3, 6, 10, 0]
  - [22, 4.1500909695103754e-16, 4.1500909695103755e-18, 4.1292883775124566e-17, 0, 2200, 2, 6, 10, 0]
  - [23, 4.1500909695103754e-16, 4.1500909695103755e-18, 4.1292883775124566e-17, 0, 2300, 1, 6, 10, 0]
  - [24, 4.1500909695103754e-16, 4.1500909695103755e-18, 4.1292883775124566e-17, 0, 2400, 1, 6, 10, 0]
  - [25, 4.1500909695103754e-16, 4.1500909695103755e-18, 4.1292883775124566e-17, 0, 2500, 3, 6, 10, 0]
  - [26, 4.1500909695103754e-16, 4.1500909695103755e-18, 4.1292883775124566e-17, 0, 2600, 1, 6, 10, 0]
  - [27, 4.1500909695103754e-16, 4.1500909695103755e-18, 4.1292883775124566e-17, 0, 2700, 1, 6, 10.01, 0.01]
  - [28, 4.1500909695103754e-16, 4.1500909695103755e-18, 4.1292883775124566e-17, 0, 2800, 2, 6, 10.04, 0.08]
  - [29, 3.5872657664071024e-13, 3.5914158573766125e-15, 3.5692450495146986e-14, 0, 2901, 3, 6, 9.53, 0.05]
  - [30, 3.5872657664071024e-13, 3.587265766407103e-15, 3.5692843711377065e-14, 0, 3000, 2, 6, 10, 0.03]
  - [31, 3.5872657664071024e-13, 3.587265766407103e-15, 3.5692843711377065e-14, 0, 3100, 3, 6, 10.02, 0.05]
  - [32, 3.5872657664071024e-13, 3.587265766407103e-15, 3.5692843711377065e-14, 0, 3200, 2, 6, 9.98, 0.07]
  - [33, 3.5872657664071024e-13, 3.587265766407103e-15, 3.5692843711377065e-14, 0, 3300, 4, 6, 9.97, 0.13]
  - [34, 3.5872657664071024e-13, 3.587265766407103e-15, 3.5692843711377065e-14, 0, 3400, 3, 6, 9.4, 0.11]
  - [35, 3.5872657664071024e-13, 3.587265766407103e-15, 3.5692843711377065e-14, 0, 3500, 2, 6, 9.51, 0.07]
  - [36, 3.5872657664071024e-13, 3.587265766407103e-15, 3.5692843711377065e-14, 0, 3600, 2, 6, 9.42, 0]
  - [37, 3.5872657664071024e-13, 3.587265766407103e-15, 3.5692843711377065e-14, 0, 3700, 3, 6, 9.24, 0]
  - [38, 3.5872657664071024e-13, 3.587265766407103e-15, 3.5692843711377065e-14, 0, 3800, 2, 6, 9.54, 0]
  - [39, 3.5872657664071024e-13, 3.587265766407103e-15, 3.5692843711377065e-14, 0, 3900, 1, 6, 9.37, 0]
  - [40, 3.5872657664071024e-13, 3.587265766407103e-15, 3.5692843711377065e-14, 0, 4000, 1, 6, 9.54, 0]
  - [41, 3.5872657664071024e-13, 3.587265766407103e-15, 3.5692843711377065e-14, 0, 4100, 1, 6, 9.54, 0]
  - [42, 3.5872657664071024e-13, 3.587265766407103e-15, 3.5692843711377065e-14, 0, 4200, 2, 6, 9.59, 0]
  - [43, 3.5872657664071024e-13, 3.587265766407103e-15, 3.5692843711377065e-14, 0, 4300, 1, 6, 9.74, 0]
  - [44, 3.5872657664071024e-13, 3.587265766407103e-15, 3.5692843711377065e-14, 0, 4400, 2, 6, 9.3, 0]
  - [45, 3.5872657664071024e-13, 3.587265766407103e-15, 3.5692843711377065e-14, 0, 4500, 3, 6, 9.16, 0]
  - [46, 3.5872657664071024e-13, 3.587265766407103e-15, 3.5692843711377065e-14, 0, 4600, 2, 6, 9.13, 0]
  - [47, 3.5872657664071024e-13, 3.587265766407103e-15, 3.5692843711377065e-14, 0, 4700, 4, 6, 9.19, 0]
  - [48, 3.5872657664071024e-13, 3.587265766407103e-15, 3.5692843711377065e-14, 0, 4800, 2, 6, 9.23, 0]
  - [49, 3.5872657664071024e-13, 3.587265766407103e-15, 3.5692843711377065e-14, 0, 4900, 3, 6, 9.69, 0]
  - [50, 3.5872657664071024e-13, 3.587265766407103e-15, 3.5692843711377065e-14, 0, 5000, 2, 6, 9.28, 0]
  - [51, 3.5872657664071024e-13, 3.587265766407103e-15, 3.5692843711377065e-14, 0, 5100, 3, 6, 9.53, 0]
  - [52, 3.5872657664071024e-13, 3.587265766407103e-15, 3.5692843711377065e-14, 0, 5200, 3, 6, 9.5, 0]
  - [53, 3.5872657664071024e-13, 3.587265766407103e-15, 3.5692843711377065e-14, 0, 5300, 3, 6, 9.72, 0]
  - [54, 3.5872657664071024e-13, 3.587265766407103e-15, 3.5692843711377065e-14, 0, 5400, 2, 6, 9.52, 0.01]
  - [55, 3.5872657664071024e-13, 3.587265766407103e-15, 3.5692843711377065e-14, 0, 5500, 1, 6, 9.38, 0]
  - [56, 3.5872657664071024e-13, 3.587265766407103e-15, 3.5692843711377065e-14, 0, 5600, 1, 6, 9.33, 0]
  - [57, 3.5872657664071024e-13, 3.587265766407103e-15, 3.5692843711377065e-14, 0, 5700, 1, 6, 9.45, 0]
  - [58, 3.5872657664071024e-13, 7.174531532814205e-15, 5.022172072969941e-14, 0, 5800, 1, 6, 9.39, 0]
  - [59, 3.5872657664071024e-13, 3.587265766407103e-15, 3.5692843711377065e-14, 0, 5900, 1, 6, 9.24, 0]
  - [60, 3.5872657664071024e-13, 3.587265766407103e-15, 3.5692843711377065e-14, 0, 6000, 2, 6, 9.44, 0]
  - [61, 3.5872657664071024e-13, 3.587265766407229e-15, 3.569284371137704e-14, 0, 6100, 1, 6, 9.22, 0]
  - [62, 8.048555874546302e-10, 8.052143140312709e-12, 8.008176723989573e-11, 0, 6222, 1, 6, 9.26, 0]
  - [63, 8.048555874546302e-10, 8.048555874546301e-12, 8.008211982024253e-11, 0, 6300, 1, 6, 9.31, 0.01]
  - [64, 8.048555874546302e-10, 8.048555874546301e-12, 8.008211982024253e-11, 0, 6400, 2, 6, 9.34, 0.01]
  - [65, 8.048555874546302e-10, 8.048555874546301e-12, 8.008211982024253e-11, 0, 6500, 2, 6, 9.37, 0]
  - [66, 1.966908803005637e-09, 2.771764390460267e-11, 2.10705860802109e-10, 0, 6670, 2, 6, 9.57, 0]
  - [67, 1.966908803005637e-09, 1.9669088030056372e-11, 1.957049548925024e-10, 0, 6700, 1, 6, 9.59, 0]
  - [68, 1.966908803005637e-09, 1.9669088030056372e-11, 1.957049548925024e-10, 0, 6800, 1, 6, 9.7, 0]
  - [69, 1.966908803005637e-09, 1.9669088030056372e-11, 1.957049548925024e-10, 0, 6900, 1, 6, 9.66, 0]
  - [70, 1.966908803005637e-09, 1.9669088030056372e-11, 1.957049548925024e-10, 0, 7000, 1, 6, 9.39, 0]
  - [71, 1.966908803005637e-09, 1.9669088030056372e-11, 1.957049548925024e-10, 0, 7100, 1, 6, 9.35, 0]
  - [72, 1.966908803005637e-09, 1.9669088030056372e-11, 1.957049548925024e-10, 0, 7200, 1, 6, 9.33, 0]
  - [73, 1.966908803005637e-09, 1.9669088030056372e-11, 1.957049548925024e-10, 0, 7300, 1, 6, 9.35, 0]
  - [74, 1.966908803005637e-09, 1.9669088030481727e-11, 1.957049548924602e-10, 0, 7400, 1, 6, 9.26, 0]
  - [75, 1.966908803005637e-09, 1.9669088030056372e-11, 1.957049548925024e-10, 0, 7500, 2, 6, 9.26, 0]
  - [76, 1.966908803005637e-09, 1.9669088030056372e-11, 1.957049548925024e-10, 0, 7600, 2, 6, 9.38, 0]
  - [77, 1.966908803005637e-09, 1.9669088030056372e-11, 1.957049548925024e-10, 0, 7700, 2, 6, 9.27, 0]
  - [78, 1.966908803005637e-09, 1.9669088030056372e-11, 1.957049548925024e-10, 0, 7800, 1, 6, 9.27, 0]
  - [79, 1.966908803005637e-09, 1.9669088030056372e-11, 1.957049548925024e-10, 0, 7900, 2, 6, 9.4, 0]
  - [80, 1.966908803005637e-09, 1.9669088030056372e-11, 1.957049548925024e-10, 0, 8000, 3, 6, 9.3, 0]
  - [81, 1.966908803005637e-09, 1.966976514317894e-11, 1.9570488695602604e-10, 0, 8100, 1, 6, 9.49, 0]
  - [82, 1.966908803005637e-09, 1.9669088030056372e-11, 1.957049548925024e-10, 0, 8200, 1, 6, 9.54, 0]
  - [83, 1.966908803005637e-09, 1.9669088030056372e-11, 1.957049548925024e-10, 0, 8300, 1, 6, 9.57, 0]
  - [84, 0.1646096561288131, 0.0016460965809572189, 0.01637845398548412, 0, 8419, 1, 6, 9.43, 0.01]
  - [85, 0.1646096561288131, 0.0016460965612881309, 0.016378453987460944, 0, 8500, 1, 6, 9.35, 0]
  - [86, 0.1646096561288131, 0.004075510312670867, 0.02422138673854178, 0, 8600, 1, 6, 9.52, 0]
  - [87, 0.1646096561288131, 0.0016460965730895837, 0.016378453986274903, 0, 8700, 1, 6, 9.73, 0]
  - [88, 0.1646096561288131, 0.0016460965612881309, 0.016378453987460944, 0, 8800, 1, 6, 9.64, 0]
  - [89, 0.1646096561288131, 0.0016460965612881309, 0.016378453987460944, 0, 8900, 1, 6, 9.6, 0]
  - [90, 0.1646096561288131, 0.0016460965612881309, 0.016378453987460944, 0, 9000, 1, 6, 9.44, 0]
  - [91, 0.1646096561288131, 0.0016460965612881309, 0.016378453987460944, 0, 9100, 2, 6, 9.5, 0]
  - [92, 0.1646096561288131, 0.0016460965612881309, 0.016378453987460944, 0, 9200, 1, 6, 9.55, 0]
  - [93, 0.1646096561288131, 0.0016460965612881309, 0.016378453987460944, 0, 9300, 1, 6, 9.56, 0]
  - [94, 0.1646096561288131, 0.0016460965612881309, 0.016378453987460944, 0, 9400, 1, 6, 9.69, 0]
  - [95, 0.1646096561288131, 0.0016460965612881309, 0.016378453987460944, 0, 9500, 1, 6, 9.72, 0]
  - [96, 0.1646096561288131, 0.0016460965612881309, 0.016378453987460944, 0, 9600, 2, 6, 9.56, 0]
  - [97, 0.1646096561288131, 0.0016460965612881309, 0.016378453987460944, 0, 9700, 1, 6, 9.65, 0]
  - [98, 0.1646096561288131, 0.0016460965612881309, 0.016378453987460944, 0, 9800, 1, 6, 9.73, 0.01]
  - [99, 0.1646096561288131, 0.0016460965612881309, 0.016378453987460944, 0, 9900, 1, 6, 9.59, 0]
# checksum fnv1a64 a5ac9e5d51a33ae4
