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
  selection: random_search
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

rng: 16624091805976548540 9063803311430317425 16666226412129230770 4064356666110427587 5087833285403271112 1366924671144832836 12650789529370705965 14662488158250530058 9665528285041557851 3044766319102785395 3597918865572360031 10139167779951515140 15458177355851872273 15017773568391804323 14728887304059566444 953789613504014501 3529884908645701234 13544136528669328847 5279563389055036631 8559948653295574997 16111607273688197878 2096293179067446477 5205080191262509514 8653711924919082701 221515781293830548 13291056159947715249 11239984082064276178 1208838679898599834 5808312426086618968 15631301061261004006 2343051982627891541 3448355002531489259 265419260680097757 6053577844525586999 11216906699188029110 5947673425700900104 3380222526765279984 9637944358036336964 17074700808617284446 4394631781778029402 1806911300015420045 2961448379510404688 8678422574586103713 1194338383524778204 1028502852635905577 3866192849733387495 14011979204505086379 11024281594413999148 777712225050033275 8928317453307544077 119515187071056116 16656456648531027921 11053141092780428489 3947743827407007614 7508598836866177931 17874288423207761157 4821102070419259989 16096790176312992617 12070354033657089169 8609713019536682331 6720093004446561065 8579675888349781967 7420508989449165795 10712602496612482708 8615053375539663731 17315481622184136572 14617590531895916525 11416267764880072162 17546966860663811202 15055530131964526383 7448836641884599261 13854301487718491836 11764174257068536528 16785080766421445499 14768676816553911851 4847054937967142217 14265220595411668968 5808347226091704742 9280755000042866406 14065761447320029768 2262943696105391410 8039135981688378380 370404114533720221 12738882829409660023 6684536128243415359 16441939846543213146 10806040414578913154 5528226816495109928 9263487624276943571 17673300707061840160 10782610230187283933 3089338420183809495 2611214042672361191 10200473632488231574 5120574783218293438 10518354607521121060 2524489511618486744 16097909023522534012 15862222596763313075 15005597868605240030 13308654030681490348 12075498628618829440 13061689465394605032 8747488211707447288 15368209700109782947 17337119315442209742 2350326210734004286 12359113596242246480 7859099172077120103 11680140232602528216 3033425397022433482 5677831381079796534 1254619582615392419 12764995336384624083 2308016703344661629 13575744279735354201 13186192661972479159 13455922099405973815 9763816098023289983 10150932199014694519 15989567901287200234 7286774170168819040 8031087113198435553 11970007237179356295 10283410925118649415 10170140027517776208 1449856792612913408 8739537573757539612 10727738829584530975 4153790164340908865 16465425907868752890 3919170162149354837 15573020474165070641 10493124035390417308 1992481981938568264 16922367756412134166 4691576775646845927 4705782393932484567 5535389971543229705 9965266073337642746 8276037274478404400 1839067150922301596 9514963438418576631 7985826903023162988 15371086436909088395 18420643727681118011 15285434033310946807 9082825291895096292 10216262671432981368 10166852433333915246 16364874850769545492 12015753499623099289 617642944226847511 5354000782185575377 11031651350558873911 16511228514273321548 5373639609259626737 14767530498458566821 598282453427996040 3693699388496565034 9800897841653117573 1924813285339384491 17898921703039775584 8610481094004633177 3035372946118986092 16002998368886795899 11310870064473708657 9575718076479886102 11000880572349908093 824109531316651932 17352982247467154227 7159633435576877327 3086548907210388895 8836762768085753470 16302167619772100386 16493587816877919979 12063956307104140895 17487885587383312965 13085554451187308138 10712736472272868560 10783851431478327639 2903095938820859894 7164789257253234469 15823115716784424469 6039684065574510247 10548923585585473119 16371503392764971294 7110611772630747456 3509261553521917352 15638300259242902158 5596193045504912398 17027210153653689261 8284167122327521126 4592168611940542519 5657200454612854949 3667508861524800017 8411671982326229220 16658189851655618323 5234270696422112674 16842250984707065429 2374801146799406821 16343354086155537358 2193013830923100808 8079805930221844312 2564675574683903340 10542531710360500429 12491136190972817150 4758599340825344373 1803517177446707626 6613390441216228828 3441764553793494185 8144834769182650301 11962403836560021631 13636081382651885792 4334119569591270493 5186436603606364705 944118942185242359 4103744809053398817 7262715132242418975 13889287073913656844 6625407069828192734 17988252771685084476 17220067708302104211 7379199650298184348 6689485716111658085 11124585765955816597 12197848193308550385 2130819056987728001 18042748845641677786 1824129607713159469 4067135944471086214 11051917829549375428 16427271148512826986 9247748380933356391 18234129166062453049 1303950897488847463 3646344202927587634 3624020694320939678 1409428573969666217 8632873516107462051 318624037171442306 9965064150221489595 17365060411980768850 8408545535527644907 9928789721291324499 14000014545207568077 10083832088758753019 7143584065773198332 2880372876137410595 9560438899813393521 7590971355243039237 14422048234522948735 2544780382315577131 2902302156172494406 13543959020795398011 8250108400114607290 4988152437839549654 10666431197024221910 10501224440451054995 6802700350775053901 2699190113689114227 13302305560644461245 3859563212240827807 2650135024347322800 9347453336414574023 3738159864093719230 15025411465610869696 5961667502427500988 9830057181064446809 7219713928570399118 13302236889220791177 9438030589043071159 12254888099829834194 2759079809570049621 17787953817073072714 16360204532042851802 10345659142801752782 8224745428432638328 16861266754800183920 9700735708974949809 6030458679892120413 2323084388827077499 15800548859873226382 7425465820869312239 15404893854794324986 4317563893080647141 15131210804557626569 11284985878557512235 3113364482661821032 6161962936935639235 14652201757319158660 14785988544699953503 9123137813812903958 2228175770549343976 3763834562170206535 1294439437919325072 13648605906934137739 11331425208463983504 15294942386225345687 2488110771317805699 12535363795994490469 1075644779073351731 15138490723252892700 16931503315417598159 10163965469821692238 2374765286339599763 15482475332420481802 18138121548110505895 2607129783321959628 7076228593735275039 15623462677532989063 16952233794840332306 259
next_genome_id: 10000
next_species_id: 1
threshold: 6
innovations:
  next_node: 7
  next_innovation: 10
  connections: [[0, 5, 0], [0, 6, 5], [1, 5, 1], [1, 6, 6], [2, 5, 2], [2, 6, 7], [3, 5, 3], [3, 6, 8], [4, 5, 4], [4, 6, 9]]
  splits: []
genomes:
  - id: 9900
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.32178101073633014, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.21468686687706362, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7523114874333188, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.32121297649525893, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.883320052516471, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8655908508276955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6227840729418563, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.05760986049044181, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7273870951396164, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7475575522549107, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.09450463378575491, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9000767094251783, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.03201793180803558, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2612857836948914, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6598213900455758, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6178432902367874, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8651308429124662, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3238700390630085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2050975359834155, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9163930326148702, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9680066188296725, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08188238304857531, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7117468749811435, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8017803609022129, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9312585175008787, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5923231652146037, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7847348112971886, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.31796731146155, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8118383236814475, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14296082551997613, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9823137251057954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.21599327702456161, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9650135617105156, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.45931020094920316, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2666175960001491, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5608448898830618, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.06534617789771024, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5496065340841305, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9928072638141681, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7042988184460242, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.08165636703690038, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5139426384202208, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7208039129351351, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7913692487025159, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9488089636624513, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.43091904143969506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1348776901822979, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.08925167619360219, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1155771218086914, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.41593759804480857, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2178826212548448, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8647971803684551, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.29957869323256436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.04750801760851231, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.05443898712175943, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.417625888197491, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4256307270760855, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8397737386998165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.771595487633493, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.37818242677600433, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.961433020669725, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5824827771043435, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9797468442190478, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9628844614862018, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6187146018793319, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5644793296363213, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12918766177541063, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9741006176194311, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.30622974760892663, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9013792221652637, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5307570909504951, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7611539673582473, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8811033578004297, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.664079064255451, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.320774400048512, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9137473044711679, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4573580290323265, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8454828248276793, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.15111130535296913, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6132909301767313, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9622952077579958, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.27268870095070086, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6217407119679899, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8671003124215628, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9543286677243967, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7730190741974086, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08540161714340355, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3852617127446205, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2867526963073479, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.524194867818649, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3710997082626384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4356802034151397, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8973335792497898, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6327008299558698, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3087064595919615, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9934022240478582, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5894812234911044, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8548890567950744, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1615636916018175, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9326527020892204, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3006337697977759, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15091506044914893, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.05376108792274703, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9624916125050391, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5045200847793987, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.24330102204897197, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5957185567470673, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5538913762698199, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6619730967272441, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.835934111853377, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5163902053973672, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5375468262796212, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.154474567053688, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.32957720978177174, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9978911551503877, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.22215749870730805, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3122744100256072, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.11755334542466445, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9903492822511302, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8124220466904699, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4927949355861221, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8335088619406623, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6150765143936212, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.03125035239819307, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3461555789330206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.14623222358922217, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2819455439067262, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.96865560304551, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8802058621128532, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.04950249036483689, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5824980842151881, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6131817623301636, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7873047489562015, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2591453423818011, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7819958443052526, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3757860942382092, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10031323825569594, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9547659985658647, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23368855752269346, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9764171775042287, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4018977026474442, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6123592106192073, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5670244276598195, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5983385663197178, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6693763231366414, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10605125132874771, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6361799915557491, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6553298009343953, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06055982711300101, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7069046310074913, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.37002737666546004, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6939916588122856, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9832939674560608, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8121695451415107, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5871255881077388, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.008242679674994147, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5953252897254888, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5671032302237047, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3741516393583617, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.03193008602812086, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5574875920839579, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.825181968265301, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3488583792483779, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.23709400664016234, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8619989462972641, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4064288770205593, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.19543470134657337, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.24653992419701698, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.023205263341877114, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.0706188105672767, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3505709049731123, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.059658807401616665, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.789158317203015, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5688529174526107, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8982233708031921, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.44443051676924994, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4466234334010897, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8194205043336356, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.30586182338324464, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7132234720051236, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.909178626038581, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.617362644185216, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5380100461079662, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8649847892339038, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5715847262415361, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.004021773526710515, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7033487478850498, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.937601280217564, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.053066019787122, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.046677787199248755, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8705212640651929, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8205924840762144, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.20408447201129887, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.697722961819923, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7930164796635986, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6579942077790804, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9569750009401281, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.02315833614895979, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2639606372566363, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9223721014800186, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9054411073829443, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.35991091267404496, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8383869639046932, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5334703647989545, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19128316012218027, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3748457881661873, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5669280915933703, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9460276420137483, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1591308947030079, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.016758773433684704, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5486145261704631, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.304638580556029, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.024668747419624992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2494339327589239, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.596104015412928, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7970909224401797, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5104747449495817, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2197291711022804, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8880172368600849, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3783036590144644, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.42893735284631007, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3938989386796856, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.22696040930321626, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8557877009349117, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.48263047247158064, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.523730399762333, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5534322840364914, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.044232524870974954, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6482273195003794, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1881094841058928, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5078048536976456, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.03013022121682618, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7376863342865914, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7704309265942288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.18459690643088988, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5296131602913545, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4350155825801387, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.23226420266048264, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3419025606611683, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8875818029174141, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6240590047414616, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.005339914088487552, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9744462494310231, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7523476126580828, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.604696746260271, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18564711788817156, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7867191748048381, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7183033234559393, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6730128041296461, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.23624029984375916, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2294231154430879, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30868159859204747, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8592392418361852, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.17652583745267503, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.25371814193232467, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2458328694364229, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9318957206840928, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5446664334115576, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.16423874492332113, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2550848712257947, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5021788140471992, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.885133672486514, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7533686275311366, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7899741037492094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8647872022534044, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3537435901358379, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6584171218531549, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.33477161761165175, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.20215437359079558, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.44371563143823933, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9934825040822073, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.45948967087490455, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9282759931057558, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4628477397937192, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9825050783696854, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.003068316045707231, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.424953592963077, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6384367589255908, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8767384060222789, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.33111751831360614, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4149690887935973, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9258671367867526, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6093500540444072, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.853055678539461, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5420872421219989, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.23826468822308966, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4043166941255638, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8379582913918653, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5409320352803537, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.27713068529347584, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3506624801215925, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5443392649391099, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.927037628154779, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3260829790518762, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5355624069756166, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6785775891286805, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5480771016348784, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6476088029957525, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5741278625537023, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9725193909452998, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.811223880250278, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11603333002686411, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5665338837418517, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6697315764145109, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6607195233036516, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.700692587848976, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.34885681673308655, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5756635470166782, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8972630224630977, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9146856995605868, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.971290810107811, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8482641405786031, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.21515860231285022, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6547883542139175, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.48740308408051347, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3348704399331306, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2943507305173243, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.002502194418230408, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5240595468684532, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9654406311757655, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.34946044695971823, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6282782514463288, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8496028922555801, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5289526242166607, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5011179279152778, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.17369159784380406, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22441528400267008, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8414148577928524, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7354631589974916, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3348517527009758, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.382729601793824, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7036839526292891, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.40857473248762055, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5312921181829273, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7527680698832631, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5668135209408318, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9012017514974751, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.32476397604395224, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9728445119218303, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6502583482874378, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5845944107845138, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16097449758364002, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7758254527631021, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.39105704322805956, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.848357353180863, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4062427852239645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.06721805873999243, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3844560882483614, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8948753013361717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8018810232289872, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9634767068766208, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.33558303009412405, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8584799044405567, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.23288307088722293, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9327267635678074, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3514063002547332, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5722540412144543, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4735177011028482, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.04127540737541113, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.42047118303651043, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8209398588379879, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2594896187612252, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3579852394954848, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13016577610265023, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.18596685206004415, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8245648647237491, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3403638417564341, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11815395852611221, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6004384288721891, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.014676990355235287, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5065867048886825, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.26186879186971934, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.34909562243087033, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.919443714209458, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.75890431436974, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7914794772754976, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.20958400881977757, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8715544341091943, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9399447047128004, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9771696558490479, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6045049104214935, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6878504695424725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.12489811697787134, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8567103619296996, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.49582800930930127, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.23035781951954037, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5720934095492165, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8819753603588418, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.272172303520271, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6599464417515732, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8396759787011425, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5138137339445079, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1633305714479405, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5495857537757074, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9996343821995306, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9345965134205307, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5766256031104471, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5941439365714165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7857081321144226, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.017824590187228262, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.26318662394077275, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5781208059342968, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7229996586353931, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3899615201152433, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.836777279103496, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5514903925312364, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.20488478421619494, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6755144775214947, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9190482592505822, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1234432018991547, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.48992977679201166, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8402483170899915, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.16525328472465883, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9163966707399158, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.26321037795758473, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.34359983573891073, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3383523742242447, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12523951805722477, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6998334735391891, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3183849182862881, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.08024905258293336, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7874357465702395, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.17077403691663995, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8817165082113121, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08096117059967955, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.43722268468785397, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.17771395086921182, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5297935731973828, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1956716440315729, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4601857641343079, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.12809059323645933, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3652100440726105, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.056905007965821985, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.10195225577006695, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9613811256987057, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22271328530911405, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4192452103137416, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9920772060061409, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9200403669087276, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4366540734717681, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.25687275565828416, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8356811859199795, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.39025625164897493, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.21646108982905332, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.22277401587037504, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7624232913135871, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2873491646995199, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6275308916104287, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5253166731713568, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.08705228364178108, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4806559433336923, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5299083597424277, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.49269564630347706, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7773835333134962, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9167568534221429, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6710407956148807, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.677157416836295, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5557704411498703, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4094161373800813, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6680074557861031, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7257887189224161, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4782080134252933, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.25135705614463144, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.25693050273778906, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.23328641363285763, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7457370104861964, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8110369098395491, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8757817557868757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.441881168188361, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24144951455753816, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.932827151445583, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8389081413642754, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6307272393432899, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.846499839927985, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.06770943639890281, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5727951474565496, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8266444446031866, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.38787077736871955, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.07407343302253855, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7293801309016419, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9622136749338241, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15265694276907804, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.794576372588869, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4793566273309178, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.40300257648534266, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.49872161115520774, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5558701055614352, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4201444776674548, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.05700667956766181, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6199858250711736, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2168797684430679, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6715019410939862, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7633962790445572, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.27642686114789106, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.0959505025667291, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13261815077913086, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5548834963524805, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9323542321189393, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3365657832798876, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18721003047890195, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9910812838020091, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.07322784675899019, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14856038999191123, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.869906794648998, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18525350243792005, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8943394912614089, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9159597948108418, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7608545014753401, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2983750039903168, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8049835505007785, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5519515524865684, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.181947406660929, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5001916689873112, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.022719682258627527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4546728563496589, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6867784006103128, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8406589895942909, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9342797032994574, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6487560896893487, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8304294943740294, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8681672910455789, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2698328728834598, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5349291484690808, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.38368216022751844, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.28637575479940813, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.976811255759984, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.863374698234765, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.21457885908868146, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5748378402184173, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7757651545319826, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5295350128699798, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2691162645239493, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6359423829999449, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9510884002604691, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9349009859294823, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2235939180436255, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9197268890258279, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.527596646340772, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6198103679676334, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1686797998159566, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.84795441354799, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3385374178245717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.48797980898315885, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9163715732350606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08975824629928608, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6175641509519922, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3731700440627239, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8530958140938922, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7260406464396214, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8826777037041367, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07831162451622187, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7420583353128749, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.06646258337108057, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.801370916103429, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7871424428927636, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3705764497116226, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.37895004797755916, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.015078357613419024, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6625635472869411, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.600614240444312, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7689240441470973, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8962035545374849, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9570350986060847, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6630651348534495, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8177245000271391, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11531294556143323, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14288048584050972, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6483518575144449, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9328509923493065, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8087012295774869, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.23794677653817642, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2777177992542439, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3533817255922773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9650686308331355, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5095678004833151, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7208381000137818, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7838357756626315, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7122415908780166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5616322424134446, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.23157571573206814, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5751388468998226, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4913249013702454, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7116857114329802, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1080754189830666, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4031867105200009, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.96270540819857, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7217946284926813, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.14857645785337925, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8850935986151471, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8493043107252969, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.80124040097062, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7832048664553051, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4207114885126173, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5641872040993825, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.11945311364065181, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9352249146498883, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4679351896135464, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8855305060416727, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8758813007942943, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1981525291534254, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2808851078295742, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9532386810318467, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3372550235044398, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0731430735960783, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5171523160814395, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3209314884228618, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7434795228071609, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.38873013227418984, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8925105363169588, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.648281122838892, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5035875313465059, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.28352322053883006, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1998137457295035, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6503439838024145, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7302061614878772, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20930772272002773, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.48183981987144753, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5435185997066074, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23669874695374915, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3228818665661657, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.009174104532964966, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.11335286727409266, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1022984572840977, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4845420539323888, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.02216761666456657, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.019602657332852047, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3123947846652013, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9390326561714837, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8724409894455829, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4261128541738317, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5169890063633718, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.10943793955231795, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9456601005837788, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.07954852505660259, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07424965172840614, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5557350045299576, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9826583711500014, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12890004377839448, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.49366204046180306, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.20179081631717577, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9871607863315375, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.940344497150527, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3949740013214438, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5092289381785831, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.02073230067516829, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.25565440326414923, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6127205453103255, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5602156724259488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1579647345888724, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.49619794804342887, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5822328305496132, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.07623344883419447, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3181722662404525, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4829748937958307, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9011511018737592, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9684003166520485, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9524095218984181, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6145543390610426, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8002762874133937, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9319370747898374, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6958826426577411, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8435219053566534, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0015915900975400632, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11309345948428251, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1945561589975373, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.33078773839772957, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.06247551200339019, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.29632116273656073, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6922610870328587, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6033825225673728, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9443086335720625, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9466513209949059, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.29250604186632945, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24519950882930464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7089957606336705, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6202619887727046, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10231949842913624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.636036800497157, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8435184931149631, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.22181301756043892, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.05594840862396633, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5429650172748672, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.08013813223309318, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.31894280981482614, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19761187206795494, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.35587787379265157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4659517998975742, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6587465898265195, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.992796065222501, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6729778611039379, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.03881710676231509, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.062752388744727, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7747413580778282, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4730269782853669, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7549985843961706, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8619047851337598, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3395273118133715, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.291982836172749, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23275887475425394, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9344255174540836, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8534598779627303, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3739577339256801, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.09187534718896107, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6877012285691917, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5155609888171695, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.749634361448533, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6296646564327744, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.08565501404195563, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9351554101697108, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4492324487915871, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9920060476059473, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.929442803747843, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6194340219151373, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5430764931302834, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3362667459774593, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.27217099599547745, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5714133870144238, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.06120373639760435, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21481997146245502, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1103807251982325, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3188876746899376, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8765046676124764, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5912874162598156, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8572974040599901, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2680748235870902, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8882684762791304, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1637021451035463, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9935081145331157, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.46915791859536005, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9183170822097808, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6755200147357996, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9942470838436193, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9946232680596001, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8075701703860265, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3478972288702624, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9058389608927053, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.46466763398637245, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.38286473126365395, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6517857460380756, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6975765805642653, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.44564525323643633, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7526323343617549, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7495092704116946, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.37334760621710594, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2920157164827708, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.617306482491006, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5262526122927578, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19991610760346612, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5898224575523816, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.44706538990795863, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.926073935628722, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.32096342267780287, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14856882509611014, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9991838771875565, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08334263289255084, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2853069536980304, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7791111257855854, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8694222621698384, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8992003171234293, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.615438875932729, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6393982873793238, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4202964282712922, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7156829178468547, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3205618983295333, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19738971885098278, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4676422609855644, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4998568046692773, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7502178303763958, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.052375566788979366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3849750319779932, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7673928300456443, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8806875198822179, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.23295381711612473, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3327971039620361, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5145577973836271, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7505846830894309, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.06978181483925527, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5155542681141436, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.08320482929078166, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8592309355058747, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5331077069882884, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5380711040313435, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.20432148811061301, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7489430461958266, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.24748190381098834, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.008458552515740347, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4534027266893532, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9269777001855464, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.32558871301416215, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2930807548262535, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8271746165930376, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0591980666940084, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.17187744301411767, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.42214513080216576, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7235370223355622, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4936871600644328, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.38819266340004055, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3541168121467426, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.42484451624521635, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7996480906900607, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5007570772636116, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9317484209996574, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2022125032075961, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7468813483852474, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.787254543522254, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2520952058424577, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8805350012939803, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4656864304002213, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04655234094380534, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3533053042084451, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.09829709867050851, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8520840018507245, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.317080840831202, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8608371575701164, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9850107119445388, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.762746974129801, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9076512739625546, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6874959168629595, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4993095664400462, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3418228767947098, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1585569476032911, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8118149759260238, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6584709875011816, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.35255482018243445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3010020843612575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3326406406874738, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6351555889703759, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5493880690066129, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9473123654378419, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3877538255418356, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7753439714489279, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8484123395797414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5379688960138287, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.32829115614824467, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4433857484089818, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.714847015441124, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3927492568130442, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.163824096720804, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1773675027164694, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.744807157869362, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13158740422104498, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.049375930851398575, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3911736420146146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9841488306452912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.22171925341966503, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6342225124758831, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3777117115580906, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6809607270700289, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.10105291932621263, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.31357045595732, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13469181966124255, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.12401451358611348, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8473936991144142, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.37864801189599473, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.697133962237483, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.013672675777551602, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8441274237228249, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9120312310437912, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.49442409306424295, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.23915760650151063, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7041190491335536, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8044205337697787, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8551825744655004, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6076478027030763, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7681194987789555, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5100916851281456, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7466563611280788, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.23845776125568907, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8214499530248187, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2597758317129677, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9982999613172512, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.311421083198145, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8852963151943736, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3514880362633368, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.05475410478811149, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6622109947113992, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.050833972709293684, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6807661178043449, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3151615120991813, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.001652060481364348, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.991268323544338, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.12131079578041737, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07269769363811407, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9288738808644001, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2248051528800259, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4798622540385078, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5193330216456233, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0157556316479599, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.794019160867868, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.069171368954138, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7385673732816422, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6114031649495186, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.30170440332078674, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7157600620474529, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7903578982657118, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5290218062433254, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9552227731830676, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5284146415426729, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23920063324954044, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9769231610426148, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5961877449120958, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.686317119219225, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2532625324270317, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.15999434407602275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4913283089729654, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6874316780523486, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9501428253680306, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3156103718258989, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.015416144161451761, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.22580834203176203, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6706351760984037, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2344608745145489, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.932462640751935, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9327149625290345, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5335753098315617, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3522045933298654, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.39547939045601166, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.05333556429931363, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6659659405177962, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6955737464493115, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7195356548633196, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.27607560876859516, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.798330273670373, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14071312631922672, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2459850046961931, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7979994313836838, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8042726701928515, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8182451840463376, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3763806474209579, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5383998208965313, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6596758209728959, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.39349222537079154, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7406805231840847, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6126683958892607, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7694704232208602, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6494184461296375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.41557403874554155, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2413168966540835, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.574569558138933, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5456588725083518, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6146757694035645, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0725489734615381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3859614666564135, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.665205372587852, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2703689592889722, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5028277320344543, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.15977868351388813, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6924094412749571, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.33674878039646106, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.10327047688311008, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.968362479654479, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3252003508315393, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8691200758177042, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.38664680116577976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8452505299096826, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6408419680273041, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3169247501332142, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6323420392404073, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6987394576647523, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3308800622437307, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.08346704990058229, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.13965625663714687, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.39848687660898263, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6439773731123328, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.39627215112239256, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9797539357210299, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6130778651670379, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3070872995502769, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2717255198573174, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.35231007495625244, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.08910586484148242, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.358513143634255, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.753641135130837, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.46256214402376084, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7871713380922842, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8660403226294056, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6560182782620914, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16774990832561287, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8817384559597949, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.40137336618050945, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.28381417129498887, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4787549271065279, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9665951241703188, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.929328893551232, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9586819810089413, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13067287446237286, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.580596700703724, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3389099364790349, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.613980692304255, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.710424375204229, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9986598249903258, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5337573425241025, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5659127579375678, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.29106951128410574, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8901032546356211, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.11291093045592882, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.37091071921191165, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8380651956772831, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8754173581077502, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5928053627047558, enabled: true}
species:
  - id: 0
    best_fitness: 4.0480101659186045e-09
    last_improved: 27
    created: 0
    members: [9900, 9901, 9902, 9903, 9904, 9905, 9906, 9907, 9908, 9909, 9910, 9911, 9912, 9913, 9914, 9915, 9916, 9917, 9918, 9919, 9920, 9921, 9922, 9923, 9924, 9925, 9926, 9927, 9928, 9929, 9930, 9931, 9932, 9933, 9934, 9935, 9936, 9937, 9938, 9939, 9940, 9941, 9942, 9943, 9944, 9945, 9946, 9947, 9948, 9949, 9950, 9951, 9952, 9953, 9954, 9955, 9956, 9957, 9958, 9959, 9960, 9961, 9962, 9963, 9964, 9965, 9966, 9967, 9968, 9969, 9970, 9971, 9972, 9973, 9974, 9975, 9976, 9977, 9978, 9979, 9980, 9981, 9982, 9983, 9984, 9985, 9986, 9987, 9988, 9989, 9990, 9991, 9992, 9993, 9994, 9995, 9996, 9997, 9998, 9999]
    representative:
      id: 9834
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.9050372666042652, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.26890552913319565, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.46723421697207224, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.4549448648510457, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.6824407491677129, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.7523917649942691, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.08671828069966159, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.27074005236428955, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.48894937023211504, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.25375437305464543, enabled: true}
champion:
  fitness: 4.0480101659186045e-09
  generation: 27
  genome:
    id: 2719
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7263050822445654, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3070134627022745, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.24650064098870605, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.536309724526062, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.05571081931054156, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8227000220907588, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.49782946230159353, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8168873721563288, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.819660535145688, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8588255601818207, enabled: true}
history:
  - [0, 1.2678464158777715e-200, 2.116739798616919e-202, 0, 0, 74, 1, 6, 10, 0]
  - [1, 7.709365596537097e-119, 7.709365596537097e-121, 7.670721916616385e-120, 0, 135, 1, 6, 10, 0]
  - [2, 1.2081585556630302e-39, 1.20815855566303e-41, 1.202102584917594e-40, 0, 287, 1, 6, 10, 0]
  - [3, 1.5953395012257956e-198, 1.5953395012257958e-200, 0, 0, 377, 1, 6, 10, 0]
  - [4, 2.905684087869244e-36, 2.905684087869244e-38, 2.8911191636305014e-37, 0, 419, 1, 6, 10, 0]
  - [5, 1.0132761401164784e-118, 1.0132761401164784e-120, 1.0081970297357829e-119, 0, 545, 1, 6, 10, 0]
  - [6, 0, 0, 0, 0, 600, 1, 6, 10, 0]
  - [7, 6.021867757084318e-278, 6.021867757084318e-280, 0, 0, 736, 1, 6, 10, 0]
  - [8, 1.08115370205038e-36, 1.08115370205038e-38, 1.0757343511214417e-37, 0, 880, 1, 6, 10, 0]
  - [9, 1.0807250535837221e-265, 1.0807250535837222e-267, 0, 0, 906, 1, 6, 10, 0]
  - [10, 7.672832134654617e-250, 7.672832134654617e-252, 0, 0, 1001, 1, 6, 10, 0]
  - [11, 3.703156688436596e-128, 3.7031566884365955e-130, 3.6845943826317615e-129, 0, 1153, 1, 6, 10, 0]
  - [12, 0, 0, 0, 0, 1200, 1, 6, 10, 0]
  - [13, 1.6840313275443342e-43, 1.6840313275443342e-45, 1.6755900146005946e-44, 0, 1359, 1, 6, 10, 0]
  - [14, 0, 0, 0, 0, 1400, 1, 6, 10, 0]
  - [15, 0, 0, 0, 0, 1500, 1, 6, 10, 0]
  - [16, 5.598245394172316e-71, 5.5982453941723164e-73, 5.570183837041436e-72, 0, 1625, 1, 6, 10, 0]
  - [17, 7.544711639120253e-18, 7.544711639120253e-20, 7.506893297516748e-19, 0, 1787, 1, 6, 10, 0]
  - [18, 1.2608924981858783e-42, 1.2608924981858782e-44, 1.2545721952369308e-43, 0, 1895, 1, 6, 10, 0]
  - [19, 6.168958386505417e-151, 6.272405113069095e-153, 6.137859410303213e-152, 0, 1999, 1, 6, 10, 0]
  - [20, 2.2079099341170804e-257, 2.2079099341170806e-259, 0, 0, 2093, 1, 6, 10, 0]
  - [21, 8.195145317018945e-232, 8.195145317018944e-234, 0, 0, 2157, 1, 6, 10, 0]
  - [22, 8.897514137577112e-63, 8.897514137577111e-65, 8.85291478836777e-64, 0, 2279, 1, 6, 10, 0]
  - [23, 2.3009883764618333e-91, 2.300988376461833e-93, 2.289454527507882e-92, 0, 2364, 1, 6, 10, 0]
  - [24, 0, 0, 0, 0, 2400, 1, 6, 10, 0]
  - [25, 4.876701553863137e-179, 4.876701553863137e-181, 0, 0, 2594, 1, 6, 10, 0]
  - [26, 0, 0, 0, 0, 2600, 1, 6, 10, 0]
  - [27, 4.0480101659186045e-09, 4.0480101659186045e-11, 4.027719260368892e-10, 0, 2719, 1, 6, 10, 0]
  - [28, 6.650710766599781e-41, 6.6507107665997814e-43, 6.617373660596534e-42, 0, 2849, 1, 6, 10, 0]
  - [29, 0, 0, 0, 0, 2900, 1, 6, 10, 0]
  - [30, 1.3540082812913828e-95, 1.3540082812913828e-97, 1.3472212296232533e-96, 0, 3027, 1, 6, 10, 0]
  - [31, 0, 0, 0, 0, 3100, 1, 6, 10, 0]
  - [32, 6.110871412748316e-22, 6.110871412748316e-24, 6.080240285458553e-23, 0, 3275, 1, 6, 10, 0]
  - [33, 4.9962727899295045e-93, 4.9962727899295045e-95, 4.971228658337499e-94, 0, 3360, 1, 6, 10, 0]
  - [34, 7.132286067253038e-216, 7.132286067253038e-218, 0, 0, 3496, 1, 6, 10, 0]
  - [35, 1.8285010427489355e-47, 1.8285010427489354e-49, 1.8193355662715472e-48, 0, 3568, 1, 6, 10, 0]
  - [36, 0, 0, 0, 0, 3600, 1, 6, 10, 0]
  - [37, 6.315265413735057e-76, 6.3152654137350575e-78, 6.283609748660322e-77, 0, 3714, 1, 6, 10, 0]
  - [38, 4.5271639261657896e-228, 4.5271639261657895e-230, 0, 0, 3813, 1, 6, 10, 0]
  - [39, 1.6135985860980664e-13, 1.6135985860980665e-15, 1.6055103217005842e-14, 0, 3922, 1, 6, 10, 0]
  - [40, 1.5953395012289514e-198, 1.5953395012289513e-200, 0, 0, 4088, 1, 6, 10, 0]
  - [41, 1.984356681829467e-49, 1.984356681829467e-51, 1.9744099691589012e-50, 0, 4137, 1, 6, 10, 0]
  - [42, 6.232120051284157e-116, 6.232120051284157e-118, 6.200881157567994e-117, 0, 4207, 1, 6, 10, 0]
  - [43, 4.74895575936303e-114, 4.7489557593630296e-116, 4.725151319941338e-115, 0, 4379, 1, 6, 10, 0]
  - [44, 5.341872075579183e-200, 5.341872075579183e-202, 0, 0, 4457, 1, 6, 10, 0]
  - [45, 7.008279587410536e-83, 7.008279587410536e-85, 6.973150145204266e-84, 0, 4525, 1, 6, 10, 0]
  - [46, 5.246943047340281e-33, 5.246943047340282e-35, 5.220642415317502e-34, 0, 4674, 1, 6, 10, 0]
  - [47, 1.3928777111519935e-21, 1.3928777111519935e-23, 1.3858958240220562e-22, 0, 4752, 1, 6, 10, 0]
  - [48, 2.5116849501081724e-14, 2.5116849501081723e-16, 2.4990949713273993e-15, 0, 4877, 1, 6, 10, 0]
  - [49, 1.9664755158620104e-234, 1.9664755158620104e-236, 0, 0, 4934, 1, 6, 10, 0]
  - [50, 5.470594505132907e-186, 5.4705945051329066e-188, 0, 0, 5099, 1, 6, 10, 0]
  - [51, 4.285526703428421e-90, 4.2855267034284214e-92, 4.264045231296225e-91, 0, 5184, 1, 6, 10, 0]
  - [52, 3.398769490356439e-204, 3.398769490356439e-206, 0, 0, 5250, 1, 6, 10, 0]
  - [53, 6.565073864649506e-249, 6.565073864649506e-251, 0, 0, 5344, 1, 6, 10, 0]
  - [54, 0, 0, 0, 0, 5400, 1, 6, 10, 0]
  - [55, 0, 0, 0, 0, 5500, 1, 6, 10, 0]
  - [56, 2.4639600402512325e-18, 2.4639600402512325e-20, 2.451609285582698e-19, 0, 5693, 1, 6, 10, 0]
  - [57, 5.233461109320742e-142, 5.233461109320742e-144, 5.207228056360213e-143, 0, 5754, 1, 6, 10, 0]
  - [58, 2.6218199626072364e-94, 2.6218199626072364e-96, 2.6086779251495517e-95, 0, 5825, 1, 6, 10, 0]
  - [59, 3.2468011382463734e-238, 3.2468011382463734e-240, 0, 0, 5910, 1, 6, 10, 0]
  - [60, 2.24647681463609e-33, 2.2464768146360901e-35, 2.2352162083142075e-34, 0, 6058, 1, 6, 10, 0]
  - [61, 0, 0, 0, 0, 6100, 1, 6, 10, 0]
  - [62, 1.5536450881439008e-47, 1.5536450881439283e-49, 1.5458573444255875e-48, 0, 6202, 1, 6, 10, 0]
  - [63, 0, 0, 0, 0, 6300, 1, 6, 10, 0]
  - [64, 5.359759234455695e-126, 5.430615647599611e-128, 5.332646980580767e-127, 0, 6473, 1, 6, 10, 0]
  - [65, 2.9505259836960207e-145, 2.950525983696021e-147, 2.9357362866341965e-146, 0, 6539, 1, 6, 10, 0]
  - [66, 7.095891514268356e-112, 7.095891514268356e-114, 7.060322911768481e-113, 0, 6621, 1, 6, 10, 0]
  - [67, 4.0878384059608195e-94, 4.08783840596082e-96, 4.067347858852977e-95, 0, 6714, 1, 6, 10, 0]
  - [68, 2.214711417718322e-37, 2.2147114177183218e-39, 2.2036100374463262e-38, 0, 6847, 1, 6, 10, 0]
  - [69, 0, 0, 0, 0, 6900, 1, 6, 10, 0]
  - [70, 4.3038785411276056e-67, 4.3038785411276053e-69, 4.282305079254726e-68, 0, 7048, 1, 6, 10, 0]
  - [71, 2.833848441137216e-50, 2.833848441137216e-52, 2.819643597595709e-51, 0, 7158, 1, 6, 10, 0]
  - [72, 3.0178653987937217e-11, 3.0178653987937215e-13, 3.0027381586785144e-12, 0, 7243, 1, 6, 10, 0]
  - [73, 1.610315694377783e-265, 1.6103633209389033e-267, 0, 0, 7371, 1, 6, 10, 0]
  - [74, 1.8034435199083048e-37, 1.803443519908305e-39, 1.7944036458401057e-38, 0, 7495, 1, 6, 10, 0]
  - [75, 0, 0, 0, 0, 7500, 1, 6, 10, 0]
  - [76, 2.675613817360632e-68, 2.6756138173606317e-70, 2.6622021348227115e-69, 0, 7627, 1, 6, 10, 0]
  - [77, 2.877956230084382e-176, 2.877956230084382e-178, 0, 0, 7720, 1, 6, 10, 0]
  - [78, 0, 0, 0, 0, 7800, 1, 6, 10, 0]
  - [79, 1.8937013049237577e-95, 1.8937013049237578e-97, 1.8842090080315516e-96, 0, 7988, 1, 6, 10, 0]
  - [80, 4.299403496005239e-201, 4.2994034960052387e-203, 0, 0, 8087, 1, 6, 10, 0]
  - [81, 8.890210081046026e-257, 8.890210081046026e-259, 0, 0, 8146, 1, 6, 10, 0]
  - [82, 0, 0, 0, 0, 8200, 1, 6, 10, 0]
  - [83, 1.0553415066864064e-64, 1.0553415066864064e-66, 1.0500515410101446e-65, 0, 8340, 1, 6, 10, 0]
  - [84, 2.6885068407509938e-107, 2.7213546579437803e-109, 2.6749000542293383e-108, 0, 8443, 1, 6, 10, 0]
  - [85, 4.65787477609389e-160, 4.657874776093891e-162, 4.6305992084729274e-161, 0, 8571, 1, 6, 10, 0]
  - [86, 6.650710766590756e-41, 6.650710766590756e-43, 6.617373660587536e-42, 0, 8682, 1, 6, 10, 0]
  - [87, 0, 0, 0, 0, 8700, 1, 6, 10, 0]
  - [88, 0, 0, 0, 0, 8800, 1, 6, 10, 0]
  - [89, 2.195841021353988e-137, 2.195841021353988e-139, 2.1848342301305773e-138, 0, 8902, 1, 6, 10, 0]
  - [90, 1.5688828751167006e-166, 1.5688828751167005e-168, 0, 0, 9057, 1, 6, 10, 0]
  - [91, 2.157149023346112e-207, 2.157149023346112e-209, 0, 0, 9165, 1, 6, 10, 0]
  - [92, 2.1612297043495524e-281, 2.1612297043495525e-283, 0, 0, 9276, 1, 6, 10, 0]
  - [93, 0, 0, 0, 0, 9300, 1, 6, 10, 0]
  - [94, 3.586342681497741e-279, 3.586342681497741e-281, 0, 0, 9450, 1, 6, 10, 0]
  - [95, 3.2799250483101995e-183, 3.2799250483101996e-185, 0, 0, 9526, 1, 6, 10, 0]
  - [96, 8.102222623232958e-136, 8.102222623232958e-138, 8.06160972275786e-137, 0, 9602, 1, 6, 10, 0]
  - [97, 4.775762440359585e-274, 4.775762440359585e-276, 0, 0, 9781, 1, 6, 10, 0]
  - [98, 1.0132761401164784e-118, 1.0132761401164784e-120, 1.0081970297357828e-119, 0, 9838, 1, 6, 10, 0]
# checksum fnv1a64 709fcd49e567423c
