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

rng: 16458397511008385142 12456292203977694091 11821690947097495587 12907826286061960910 1319589670293132775 1310047389434262927 7549437407417204129 7866622606074936959 9165254917809864681 14421764284660616007 14019083619076617802 11826691493886607029 7059272952855963136 8992753917370753890 12607191321911662724 1146732904917858739 2007954817691240666 7989944014567836726 14158996536960748532 15041664196948191249 11428373423589789905 11309372851459141301 1871034437874946135 4154392493993502205 3337280051877353737 14636259988427261096 2814755530509300547 7368359286060140574 7440531347675660868 15347292996766996906 15638738301837098471 13100071971524322372 7671551178420913438 12521891035983056956 5269912350061097145 14499078478181284717 5471550187592497244 8624818800256733159 9836012270394355653 11961063708466725751 9676896801002575777 8296550341385856216 15512898769122714561 14234277532635745405 12756414630684950588 14864830014642902572 3538401441571058761 8401729495556874655 3382684204734489473 1715515738483713958 14569880427289687262 17881576846635301279 11781958672517173045 18245806671308994023 7723041465140615079 5244037698041916476 7019720950760768999 13176070821244083636 14825272118602766618 6568213985014049557 2617947047615179505 4988442757724438053 5720175795498680005 342002354166420402 7793531363106402018 2911610224569831465 13729238901643586299 4867331128378093096 14145438784979825357 1364530164245624085 17040048080341086848 9712780337218522691 17555646043082759074 5136314201636490012 1575783697489708534 2641723983137993839 4678947523153119085 4331562275300978191 13019295103235855453 2367554958551136357 8047198609202268965 17431771418067952017 15100630231059747681 1563126504916499918 17370742691070754217 11874656827572355434 8736906237513658570 8533483072986096974 1852175199270975667 15929958903397059179 4909489094390413478 12998796674665893063 12143472926036453738 8925870765722470137 9446917663776615111 2390858372383035422 4673742361379273090 7610716622320775109 14253736284746556756 2221597733962930211 12836253303706551676 11018225882673108735 2295218512018260174 259253853884349611 7319060924985855140 4272106769178252228 18115878026945671292 17043622184956102478 11851308636416056502 6035459225859090555 11334273506408179589 16201824620609702323 17884529118422576066 16403033880762649891 7075033470336846647 11134771789528568048 17973776045783339918 12324497199462208863 3556334818136402575 1750191670245190174 11008765729041971806 6672275924718973330 13739366052759491693 2774325263535927567 8654638675164172526 10548402280899685063 597689882492372250 7859575465468695836 8176473399544119489 11774982259853370714 8474952845737165942 9932609584434494553 620615664384945190 18071358720893278488 10819609721449959468 7778311181715272900 4924403937759935240 10015730775327239898 11835634668074165925 2524178388941751725 6401295547726327834 5646291820741595949 8913470082620619064 5128224815208872869 10728651849977344325 4219818938067396167 10289941148084321581 12049683162597859809 6269856615102716112 4834501759559788257 15090485283593601978 9539351602574493615 3225714262828462924 16289075908725910693 18378367168676513453 1360764800777128218 14169600273722566425 171593074285580595 16248633554573860761 4616823209347179776 7156023749364209788 4164261981475560764 85550121105933315 904714610082588508 3072418406220735869 15146732140586465988 1586287916886918203 9510395707561272479 10041600207627205484 9077862210766707107 14763850939491861414 10488855690724584753 8816887585254441773 2334276724083755540 12664667568387430012 4300036068690513457 9931609373232486496 13518972467409046785 16684868073387757122 5620556561866808687 17915553602518758771 15644826455258541379 11941513816549850632 9241899143210299462 14982070145875647718 3384030878130287740 9022505983759055894 16529553807776466014 1103922371148445381 8538910879253567171 5928839317586997060 6634738729614747151 1660676423692122044 10119816739256700884 12602483843668393610 64728825699023028 10389675534937374544 3186173455948635790 72825646451682689 11625263312591501797 1929405203719569629 14614532456863535091 10530370998570863053 13656505203597529905 17207103583040993730 139578343722674746 4817382522171771876 3813791255941105310 5445766138351658104 4544132138304162057 3746927118716596965 13151954209956715114 16359838924102022305 709916236552526883 1281303274671672451 12476383075000215997 11676482898090598425 17066368339590470750 13482879218425227863 10802220119792560233 9394173152098060795 12253175923265310257 14112703732363066865 4902098806014744962 2036235906562218717 7905094329534663448 9032738808903996671 9908845980832530798 8669704754529443855 15048299219105822223 4924038043600716496 17154636397437153938 2122808464650440290 435416498455465578 6590512329778657904 15382393848596913601 6864265044891524758 8424415705355183840 15519457764078657673 12186641747335973607 15035085559587240498 12656069560238837537 16001253464664835096 14122067167520442038 11936353267276523422 1071565466726848746 9429656828984129084 13253264094159205762 300175996667831383 4019424634484855464 17468113011274303283 16073540367208631919 14601873126181573817 5956271828785455739 13159441278082930751 6285032875309790873 772454477765138515 15335921970286439816 4205604124994163733 17936742278840738845 5153466916791622647 6368739061087915802 17734300096563759153 10198078814272721538 3260168761036741902 13842123137339871109 7941796089383363973 7969123275844461144 17647518749655369588 17494092000456183799 14468909283515131422 11141302042876034989 18071500819500567528 16459778768064073467 17558777450124620139 6526121803926280586 3837059837508455162 12272909231956108282 13816821568610003993 11665087252058129520 11311630118093200284 6682940731404741757 11078253894223765671 7044696897057099640 8809874229725540768 15832931949055346031 4001123198416939784 1092395793702405408 4958350607454053837 7132839751955877812 535248841069299705 7717322021394658689 4156726530682764832 14845701271736523986 15178614604074492933 1183145769774243044 3191950434131225679 10252266578395597675 4506804569400607964 4590477889818828676 9924717442567307953 13523252083825848571 431120242700808325 11568163163103027640 15875302564781973305 6912129913489972953 12226691085054572454 8190153622900810633 17435906134016436680 8644520837060289310 17046282999198014080 893187958679860513 230
next_genome_id: 10000
next_species_id: 117
threshold: 6
innovations:
  next_node: 16
  next_innovation: 34
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 14, 30], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 10, 22], [1, 15, 32], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 9, 20], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 12, 26], [3, 13, 28], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 11, 24], [9, 5, 21], [10, 6, 23], [11, 7, 25], [12, 7, 27], [13, 8, 29], [14, 8, 31], [15, 8, 33]]
  splits: [[0, 8, 14], [1, 6, 10], [1, 8, 15], [2, 5, 9], [3, 7, 12], [3, 8, 13], [4, 7, 11]]
genomes:
  - id: 9900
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
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7614201666469955, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7515217199761771, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8986692673497296, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4979242221594689, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6635324806845964, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3681772877895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07984231399063169, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6135197561200196, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7229840711482391, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.39115121286632293, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2976439661599468, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.47648318022294656, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7275105878930386, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.771402111561866, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.16811040776050534, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.23784806464470487, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.295942708249471, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.27574414576134026, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8477058603925641, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.1345971292423087, enabled: true}
  - id: 9901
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
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13495873435449834, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3156994153438957, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4798666096599954, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6039128841060384, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6292676332868227, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0005923591731156752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.15969476205316258, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1127976600255243, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3962162849431348, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5325591495697058, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1281585420849672, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.47648318022294656, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.667950651935652, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.771402111561866, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5925726211973683, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.06159168837871981, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.0816510632536816, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6787296792205448, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4825404418836703, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.267644526226773, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.139919250501898, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7515217199761771, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8986692673497296, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1114817953518947, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6635324806845964, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09927905751030552, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07984231399063169, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15361665243792122, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7229840711482391, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7724709580008852, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2976439661599468, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9301023571424889, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9537432247370201, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9895643047385063, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.069636461689966, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.23784806464470487, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4432366875369654, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.27574414576134026, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1800577225352886, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.1913806576390273, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7614201666469955, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0278563557925033, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8986692673497296, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6039128841060384, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6292676332868227, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0005923591731156752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07984231399063169, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16828534147631913, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9693397119935687, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1508599043507752, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5817521495918185, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8918710804868675, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.1190578831263327, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.690552447547506, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.42172320946876596, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.06159168837871981, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.295942708249471, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7229952120543618, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.507374109329477, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07406298883747064, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1514996167835, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7091469939980557, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8986692673497296, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4979242221594689, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6635324806845964, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3681772877895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07984231399063169, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6135197561200196, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7229840711482391, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9281818433302099, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2976439661599468, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6507297501275507, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7275105878930386, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.771402111561866, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.16811040776050534, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.04295267722905022, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.295942708249471, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7565228739554748, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3734447795922255, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7646641243265497, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7614201666469955, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.35194061203481175, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8986692673497296, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.543768058494177, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.790899751135283, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3681772877895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07984231399063169, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1178527479451321, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7229840711482391, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4356738372523556, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2976439661599468, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.47648318022294656, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7275105878930386, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.771402111561866, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.11881533080648538, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.002959292961338428, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.295942708249471, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7565228739554748, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8477058603925641, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.2158051439448037, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7614201666469955, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0278563557925033, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0040121776128554, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4979242221594689, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.18898997611688695, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0005923591731156752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8733897094153227, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6497961424620966, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3962162849431348, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.600914913237562, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2976439661599468, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5645218139475332, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.730017328089402, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.150005167678823, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.38909996812500636, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5961953618090501, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.295942708249471, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2289701799586358, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.0959618125399857, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.20256184073513195, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7614201666469955, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7515217199761771, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8986692673497296, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1483037110546452, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6635324806845964, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37883368619478563, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0023150726835929336, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6745807528950563, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1570151397084105, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.39115121286632293, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5389313260178799, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4131097236609285, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.286420662183457, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.771402111561866, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.16811040776050534, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2526238322238306, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4432366875369654, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.27574414576134026, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.159540087944273, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.1913806576390273, enabled: true}
  - id: 9908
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
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8096272516438128, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3156994153438957, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8986692673497296, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0724514366775912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6292676332868227, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3681772877895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07984231399063169, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2635963324953886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7229840711482391, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.39115121286632293, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4436954519118412, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.47648318022294656, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7275105878930386, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.771402111561866, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.16811040776050534, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13812118797481587, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.026636492677095003, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.01174571614419917, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4825404418836703, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.1345971292423087, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7614201666469955, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7515217199761771, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8986692673497296, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3361866357733083, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6635324806845964, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0005923591731156752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9030985768266755, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16828534147631913, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7229840711482391, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9281818433302099, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2976439661599468, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5645218139475332, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.380292806762382, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.690552447547506, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.38909996812500636, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14715515227761755, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.295942708249471, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.468838465454366, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.943501352382819, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.2158051439448037, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2824611302431044, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.362979395405767, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8986692673497296, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6039128841060384, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6292676332868227, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1337320269592238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.18493942036136962, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1127976600255243, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3104621865967265, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5325591495697058, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1281585420849672, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.161622918483541, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7275105878930386, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.771402111561866, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.42172320946876596, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.20390705308177268, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.0816510632536816, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.27574414576134026, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4825404418836703, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.882565932830362, enabled: true}
  - id: 9911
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
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5170867428337673, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7046806179083492, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8986692673497296, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6419900073238984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5159962204672106, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3681772877895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07984231399063169, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5913311109059143, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7229840711482391, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.39115121286632293, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2976439661599468, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.47648318022294656, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7275105878930386, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.771402111561866, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1610850247414291, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.23784806464470487, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.026636492677095003, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.01174571614419917, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.43169777043195, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.0399541189415857, enabled: true}
  - id: 9912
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
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13495873435449834, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3156994153438957, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6615046515061757, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.496127903073654, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6292676332868227, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0365844814627907, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07984231399063169, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1127976600255243, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3962162849431348, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.930589078027662, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1281585420849672, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.47648318022294656, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7275105878930386, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.771402111561866, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.42172320946876596, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.06159168837871981, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.0816510632536816, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5613033538935621, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4825404418836703, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.7704440411575897, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13495873435449834, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0904911367283487, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.21677362404008815, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3407013491199169, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3589796102119662, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0005923591731156752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07984231399063169, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1984777706154504, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3962162849431348, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5325591495697058, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1317653750350817, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.12288397405787022, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7275105878930386, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.771402111561866, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2969985967049538, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3444382183769178, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.0816510632536816, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.01174571614419917, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4825404418836703, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.1345971292423087, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7614201666469955, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.37930081422543244, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8986692673497296, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9597759849613609, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6635324806845964, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.02614507584431991, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07984231399063169, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5141892645698105, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7229840711482391, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.39115121286632293, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2976439661599468, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.47648318022294656, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9537432247370201, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.5749261433196513, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.16811040776050534, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.23784806464470487, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1476361845201961, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.27574414576134026, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8477058603925641, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.1913806576390273, enabled: true}
  - id: 9915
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
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0603904890531555, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7515217199761771, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.21677362404008815, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9330006034044542, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3589796102119662, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3681772877895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2449587681141312, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6489989897670356, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7229840711482391, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.39115121286632293, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4436954519118412, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2030566342636178, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7275105878930386, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.771402111561866, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5899314643697482, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.039255215245345, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.026636492677095003, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.01174571614419917, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6718665238347761, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.1345971292423087, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7614201666469955, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0278563557925033, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5049124945828171, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4979242221594689, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3215486574101245, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0005923591731156752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07984231399063169, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.46870952157554147, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0731304109078428, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8732041775082799, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2976439661599468, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3898307048316876, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7275105878930386, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.771402111561866, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.16811040776050534, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.36893546681038125, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.295942708249471, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.27574414576134026, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8477058603925641, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.1345971292423087, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7614201666469955, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7101167144745028, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8986692673497296, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0992157525913617, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6635324806845964, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37883368619478563, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07984231399063169, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15361665243792122, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7229840711482391, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.39115121286632293, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2976439661599468, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.47648318022294656, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9537432247370201, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.771402111561866, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.16811040776050534, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.173709334965634, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4432366875369654, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5572189326339057, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.159540087944273, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.1913806576390273, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7614201666469955, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0278563557925033, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8986692673497296, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4979242221594689, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18122121107420203, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0005923591731156752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6587509842481761, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.009517551815582975, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3962162849431348, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7724709580008852, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5694818459124977, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9647771093010765, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.730017328089402, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.395236954559509, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.38909996812500636, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14715515227761755, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.295942708249471, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2289701799586358, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1800577225352886, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4134393885500238, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.839936006037019, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6175547296942706, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8986692673497296, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0255247806587695, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6292676332868227, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0005923591731156752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.037703547252916726, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1127976600255243, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3962162849431348, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12240681600369885, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1281585420849672, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7268251036796083, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7275105878930386, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.771402111561866, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2667071491988394, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.069799971404657, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.0816510632536816, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.27574414576134026, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4825404418836703, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.102307849219509, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7614201666469955, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7515217199761771, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.135630426137741, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7514246979008947, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6635324806845964, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3681772877895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07984231399063169, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.11980436920629213, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7229840711482391, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.39115121286632293, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2976439661599468, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.47648318022294656, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.0308309647583678, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.771402111561866, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.16811040776050534, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.23784806464470487, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.02302100944436042, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.27574414576134026, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8477058603925641, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.1913806576390273, enabled: true}
  - id: 9921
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
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13495873435449834, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3156994153438957, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8986692673497296, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.219977799989145, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6292676332868227, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3814835773657769, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07984231399063169, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1127976600255243, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3962162849431348, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5325591495697058, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1281585420849672, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1685577376148863, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7275105878930386, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.09520306879533, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.42172320946876596, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.06159168837871981, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.0816510632536816, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7555022051734287, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4825404418836703, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.455488751579454, enabled: true}
  - id: 9922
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6023779911571331, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0294394694716558, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8986692673497296, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4979242221594689, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4745138440245034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4476907697836453, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07984231399063169, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6135197561200196, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7229840711482391, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.39115121286632293, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2976439661599468, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.47648318022294656, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.1649628821176106, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.771402111561866, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0201983294493793, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1660828318818156, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2661796153751024, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.27574414576134026, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8477058603925641, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.0910249658213496, enabled: true}
  - id: 9923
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
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7614201666469955, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0278563557925033, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8986692673497296, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5912050966218112, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.18898997611688695, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03260190872049695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6587509842481761, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5170017028576784, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3962162849431348, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5279655196009255, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2976439661599468, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9874312325008991, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4970299057623553, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.690552447547506, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.08669844569811438, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2552014516080188, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.24300673680260915, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.745219314806818, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1800577225352886, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.1913806576390273, enabled: true}
  - id: 9924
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
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0603904890531555, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7515217199761771, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4898875079906725, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1587519170627454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6033088057302171, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3681772877895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07984231399063169, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6489989897670356, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.1325890896374955, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.39115121286632293, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5448246388156217, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.47648318022294656, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7275105878930386, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.771402111561866, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.23110789259566966, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.767821694815253, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.030321358906691947, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.01174571614419917, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6718665238347761, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.1345971292423087, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13495873435449834, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3156994153438957, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.21677362404008815, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3025041827504222, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.021095631322372244, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0005923591731156752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07984231399063169, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6489989897670356, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7229840711482391, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.09204689117025294, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1281585420849672, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.47648318022294656, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7275105878930386, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.771402111561866, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.16811040776050534, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3444382183769178, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.026636492677095003, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.021740602829896663, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.233843481668096, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.276760394164706, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4959817052257076, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4105770121353501, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2308443541281418, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.48030200739493045, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1849219039523575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3960221271791687, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.37313658874019456, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5108519031734842, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.8524211780155837, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07343859175220983, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4787956834748612, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.036119640246632, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1439729334206925, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.2004692993266968, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6595122099252558, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.653957514889994, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3406903078236194, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.18613088467171737, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.539171849748736, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.4929313403724316, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.649193410158461, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8831725115445794, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2308443541281418, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7598054629568172, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1849219039523575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0841749454946923, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.37313658874019456, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2115713053479404, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.9616086668735364, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1315119755175789, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4787956834748612, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.223385515864528, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9780586423927395, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.2004692993266968, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.48678565553706754, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7265821553335512, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.14783430427060817, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.18613088467171737, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.25591187382837, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.205924614912301, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0487958454304445, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4105770121353501, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6118399035017745, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.019395997077333, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1849219039523575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.678549512796687, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1722041599807922, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7754028409708857, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.6052396097098125, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5936866099128012, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.826212181295878, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.036119640246632, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1439729334206925, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.2004692993266968, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6595122099252558, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4323325552740311, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.47153924354169807, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.34144731764937214, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.539171849748736, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.106602799884152, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.17587237760258945, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4105770121353501, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2308443541281418, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5318990086199409, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1849219039523575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.678549512796687, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.24579698340945955, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7754028409708857, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.8524211780155837, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07343859175220983, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.826212181295878, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.232010172211214, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3598835894894098, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.8164631728685516, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6595122099252558, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5159799238511888, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.47153924354169807, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.18613088467171737, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.539171849748736, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.4929313403724316, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.649193410158461, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4105770121353501, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2308443541281418, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.036265225082412034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1849219039523575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.678549512796687, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1722041599807922, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5108519031734842, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.524832310530492, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5936866099128012, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8427223522328469, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.666249908124281, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7749033792523778, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.2621079990117727, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1299167177581737, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.653957514889994, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.47153924354169807, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.34144731764937214, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.270937370919847, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.988818664303911, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4959817052257076, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08051455895194032, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2308443541281418, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7954685091997497, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1849219039523575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1770285425529878, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.37313658874019456, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5108519031734842, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3457769153114905, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07343859175220983, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4787956834748612, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.636642101707434, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1439729334206925, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.2004692993266968, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6595122099252558, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.653957514889994, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.25730744127304184, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.18613088467171737, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.539171849748736, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.510317149444848, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4959817052257076, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9370660719113475, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2308443541281418, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.48030200739493045, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1849219039523575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3960221271791687, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.37313658874019456, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5108519031734842, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.143462565003789, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07343859175220983, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4787956834748612, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.5772405041504522, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1439729334206925, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.2004692993266968, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6595122099252558, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.653957514889994, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0807941328426278, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.17135295362219027, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.539171849748736, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.4929313403724316, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4959817052257076, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4105770121353501, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3150208694810545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.48030200739493045, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8780592310840935, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3960221271791687, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1722041599807922, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5108519031734842, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.8524211780155837, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07343859175220983, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3792194308376222, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.831943721702656, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1439729334206925, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.2004692993266968, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6595122099252558, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.653957514889994, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7127441004992727, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.34144731764937214, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5513329802374005, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.4929313403724316, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0487958454304445, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4105770121353501, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10743522918657811, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6425823838064346, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1849219039523575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.678549512796687, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1722041599807922, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7754028409708857, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.729851837145969, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5936866099128012, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4193163448068101, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.036119640246632, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1439729334206925, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.2004692993266968, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6595122099252558, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.4105310095589543, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.47153924354169807, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.16451284746826797, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.539171849748736, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.4929313403724316, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.649193410158461, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8831725115445794, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.40788454427748033, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7598054629568172, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6176204411568527, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.556914305987324, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5821338136433275, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0980995177548971, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.29762174645749817, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.68030057774533, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.826212181295878, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.2089770576707703, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.10392244746569063, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.2004692993266968, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.48678565553706754, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7265821553335512, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.47153924354169807, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.34144731764937214, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.321485060371134, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.151996090738555, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3396274020897372, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2989445690774273, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2308443541281418, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5061482049652222, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1849219039523575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.678549512796687, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.056164952886695374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5108519031734842, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.839537477587347, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07343859175220983, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7776130462510868, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.2918380278788564, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1439729334206925, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.2004692993266968, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6595122099252558, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.653957514889994, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.049905154550614284, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3612767148282835, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.539171849748736, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5436427792131644, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4959817052257076, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4105770121353501, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2308443541281418, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4072130009779225, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1849219039523575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9701377000363203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1722041599807922, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9253461486355892, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.043599603087835, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17113318130236044, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.826212181295878, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.036119640246632, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6200123588000792, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.2004692993266968, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4661439945705212, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.653957514889994, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.47153924354169807, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.02064848811736275, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.539171849748736, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.4929313403724316, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4959817052257076, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8831725115445794, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7091330865407105, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7598054629568172, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1849219039523575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.556914305987324, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9529529952138265, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3612147414271575, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.8524211780155837, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7444459870711897, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2649972335911233, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.036119640246632, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.10392244746569063, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.9691108985382244, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6595122099252558, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7265821553335512, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5654487677604698, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.18613088467171737, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.539171849748736, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.4929313403724316, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0487958454304445, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4105770121353501, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2308443541281418, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8056342322054582, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1849219039523575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.678549512796687, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1722041599807922, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7754028409708857, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.169136700274826, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.295651538200587, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.826212181295878, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.036119640246632, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1439729334206925, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.2004692993266968, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.523822730363405, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.653957514889994, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.47153924354169807, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.34144731764937214, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.539171849748736, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.4929313403724316, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4959817052257076, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4105770121353501, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2308443541281418, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.48030200739493045, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.113404954722406, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3960221271791687, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6929409832116094, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5108519031734842, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.8524211780155837, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07343859175220983, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4787956834748612, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.4308137963920915, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.32608711774755084, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6351013649385653, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6595122099252558, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.653957514889994, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6353303480340825, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.43926361084633725, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.539171849748736, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.336865859319249, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0487958454304445, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4105770121353501, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2308443541281418, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6425823838064346, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1849219039523575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8349030452151722, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.055248125896443, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2020318677806658, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.8524211780155837, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9718525806297968, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.826212181295878, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.036119640246632, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.01031476148809296, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.4284498711467157, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6595122099252558, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5094097611697181, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.47153924354169807, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.05743697125251668, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.1990085193287827, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.4929313403724316, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.649193410158461, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8831725115445794, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2308443541281418, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.48030200739493045, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1849219039523575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.556914305987324, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1722041599807922, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5108519031734842, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.8524211780155837, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07343859175220983, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5436981121335828, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.036119640246632, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44449601126509286, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.2004692993266968, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.48678565553706754, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.653957514889994, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3406903078236194, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.34144731764937214, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.270937370919847, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.151996090738555, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.57811520522318, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5590093681803545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.37726779972216473, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.205865499972459, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.754878213681142, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20412448417818052, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0488574864216906, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6323600805841623, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8329290365064579, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7282168308849042, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.8644801337627106, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9095669876720659, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5897170260566247, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8770840380008518, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3807286629120803, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.08910713193234832, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9984611402849382, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4958265372354969, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.6354778631346067, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4005131727433177, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.26847008455768584, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9374958230299459, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.06510824242710567, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.622255791213875, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.435005940721541, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20412448417818052, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1559374562096691, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6323600805841623, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7403474209713016, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8401510741212423, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.046914807379195, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.44836892375344484, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5897170260566247, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7350875208430323, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.186494349947535, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.08910713193234832, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.488150824586125, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6059836229086791, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.544228289174151, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.10640461050722738, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.37218375653337565, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5590093681803545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.37726779972216473, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.1053684968363986, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.754878213681142, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20412448417818052, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.16793735106385144, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6323600805841623, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8329290365064579, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7282168308849042, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3938644762350807, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5860258734076735, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5897170260566247, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9613138710658661, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.29322892021069913, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.08910713193234832, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9984611402849382, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4958265372354969, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.5823584522585676, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4005131727433177, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.57811520522318, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5252587022027002, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.610931857986394, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.1659275057493628, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.754878213681142, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.651788255421464, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0488574864216906, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6323600805841623, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8343670201488742, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.954039934189052, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.726813726657949, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.27611740394887907, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7658372357576948, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7191913561772956, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.18157741421029622, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.09450998741419858, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9984611402849382, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8908919866613865, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.236099952969705, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7239933270370971, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.57811520522318, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5590093681803545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.37726779972216473, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.205865499972459, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.754878213681142, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20412448417818052, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0717844910607315, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7338673979881123, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8329290365064579, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7282168308849042, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.1439851750505974, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9095669876720659, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5897170260566247, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.352928266104876, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3807286629120803, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.08910713193234832, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.33735383668170327, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.16193638576897645, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.6354778631346067, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3214131743905837, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.26847008455768584, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9374958230299459, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.06510824242710567, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.2622070538548105, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.754878213681142, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20412448417818052, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5771145561025083, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6323600805841623, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8329290365064579, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.68511084022739, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.046914807379195, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9095669876720659, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5897170260566247, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8059731701637016, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3807286629120803, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5666028613456459, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9984611402849382, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04917304962227431, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.544228289174151, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.25073480381644425, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.57811520522318, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5590093681803545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.37726779972216473, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.205865499972459, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.754878213681142, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20412448417818052, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0488574864216906, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.38703789475801786, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2982936364727329, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.372245466772412, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.028884649092467, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9095669876720659, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6628972590866667, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8770840380008518, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3807286629120803, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.08910713193234832, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7223960978082244, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5248253806155262, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.6354778631346067, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4005131727433177, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.57811520522318, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5252587022027002, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.37726779972216473, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2424295116078734, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.754878213681142, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.651788255421464, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0182373890724945, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6323600805841623, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8343670201488742, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.954039934189052, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.8644801337627106, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.84645084730449, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3772876001712868, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1713135351963708, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5218084958738516, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.09450998741419858, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9984611402849382, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.49575505849370205, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.6354778631346067, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7309514425832311, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.57811520522318, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9374958230299459, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4477528015775005, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.205865499972459, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.754878213681142, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20412448417818052, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.791743987840074, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6323600805841623, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8329290365064579, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1894608156178688, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.046914807379195, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9095669876720659, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4780882658153709, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8059731701637016, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3807286629120803, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.08910713193234832, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.109563014565345, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04917304962227431, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.6354778631346067, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4005131727433177, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.26847008455768584, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9374958230299459, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.06510824242710567, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.8882467122888515, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.754878213681142, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.927979400651864, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0488574864216906, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6323600805841623, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8329290365064579, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7282168308849042, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.046914807379195, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.422377928277177, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4780882658153709, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7543749177182496, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3807286629120803, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.08910713193234832, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0547784765788424, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04917304962227431, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.544228289174151, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.06606846305263056, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0012284450259667512, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5231036894780912, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.37726779972216473, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5556829867364841, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5748219481069838, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.017650402086418, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0488574864216906, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6323600805841623, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8329290365064579, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7282168308849042, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.046914807379195, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4256976284818454, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5897170260566247, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.36990279950495886, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3807286629120803, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.08910713193234832, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9984611402849382, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4958265372354969, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5415622116144032, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21337514827979825, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.26847008455768584, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9374958230299459, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.37726779972216473, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2908218267345013, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6318344361718395, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.256636425371334, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0488574864216906, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6323600805841623, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8329290365064579, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7282168308849042, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.203840368695105, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5783078404188144, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5897170260566247, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0920441454966259, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3807286629120803, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.08910713193234832, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9984611402849382, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8300627871577121, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7261416805713278, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4005131727433177, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.57811520522318, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5590093681803545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.274755981254023, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.7452860704413613, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.754878213681142, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.927979400651864, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0488574864216906, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1996583294897512, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8329290365064579, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7282168308849042, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.8644801337627106, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9095669876720659, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4780882658153709, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0920441454966259, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3807286629120803, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8227133058139522, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.109563014565345, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3388142603928259, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.931882897992575, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.48101845542033056, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4633394391260531, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9178082058014595, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.610931857986394, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.9063957285957125, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.754878213681142, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.651788255421464, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6236289434339806, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6323600805841623, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8466144943628112, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.954039934189052, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.338001068819066, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2993939358403286, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5897170260566247, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8059731701637016, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3807286629120803, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.40811266845642397, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9984611402849382, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8007258987699646, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5637357845985209, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.25073480381644425, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.26847008455768584, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9374958230299459, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3429445632610837, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.7408746051308106, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.754878213681142, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20412448417818052, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1559374562096691, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6323600805841623, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8329290365064579, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.738341758776664, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.4830922377028757, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9095669876720659, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5897170260566247, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9292241442807365, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3807286629120803, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1638291702475031, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9984611402849382, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.11478459566374552, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.544228289174151, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0218553825633163, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.57811520522318, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5590093681803545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.37726779972216473, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2430464879157133, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.686276660295402, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.11308963655526734, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0488574864216906, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6323600805841623, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8329290365064579, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7282168308849042, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.8228186025245816, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.38808101533872086, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4780882658153709, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0920441454966259, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3807286629120803, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9858837832607444, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9984611402849382, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3388142603928259, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.6354778631346067, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4005131727433177, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.397846580819924, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6898220407831888, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.610931857986394, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5204544731986069, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.4662384519427083, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.927979400651864, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1163820730229892, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.08312185995304999, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4217964943407403, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.882861693654652, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.8644801337627106, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9095669876720659, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4780882658153709, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0920441454966259, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3807286629120803, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.08910713193234832, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.822943997071043, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9529100901632377, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.236099952969705, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4005131727433177, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5533625789576034, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5401973889237084, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8730162092106412, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7614052380032863, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3319451646561276, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.059834792841154893, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08050652588849838, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07974100783994231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07448460813316227, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08339198160756106, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3074436967844463, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4005796225314906, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.49492543040448134, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6466454229845132, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5463201289235546, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5798583125876922, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5175363562541091, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.19152724848629293, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1480556718364887, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2260924315024877, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9758122700063473, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0900675950342076, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.676975721575375, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7614052380032863, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1748688835403003, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.059834792841154893, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.471918129915683, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07974100783994231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07448460813316227, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4097215332042494, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.331476240641511, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4005796225314906, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.49492543040448134, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6355380252139048, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5463201289235546, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5798583125876922, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.28765893880051824, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.19152724848629293, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1480556718364887, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.17758597548245358, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9758122700063473, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0900675950342076, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.676975721575375, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7614052380032863, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.31373144282996046, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.059834792841154893, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.19388682789954897, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07974100783994231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07448460813316227, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4097215332042494, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.5705249102793943, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4005796225314906, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.49492543040448134, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6355380252139048, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5463201289235546, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5798583125876922, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8922781122151202, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.19152724848629293, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1480556718364887, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2260924315024877, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9758122700063473, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8534776421699697, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6875434639806511, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0747867469566248, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8076911964041913, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5946159088545016, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9716734744439083, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4334454334929707, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6601750187017961, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.03236533934064456, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3252166724445615, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4005796225314906, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7069538984917705, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.08381819567661053, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5683577372059228, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.39738773875639766, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.28765893880051824, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.19152724848629293, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.10746346516196836, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.081395278240977, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2710297761689713, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7085058170687746, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6537933395977789, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.678589716323766, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7330034119357256, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.059834792841154893, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08050652588849838, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07974100783994231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5747618805369251, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08339198160756106, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3252166724445615, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7474245854526314, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0249349550553495, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7507631094233207, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4506729100376683, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5798583125876922, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5497813845208084, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.19152724848629293, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9886985856073522, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2260924315024877, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6229502209321132, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6104362191239003, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8730162092106412, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0042629522972122, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8076911964041913, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5946159088545016, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08050652588849838, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.03687547398603969, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.175773190688108, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8347091600948902, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3252166724445615, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0227009232038193, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.49492543040448134, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6466454229845132, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5463201289235546, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6253558217012447, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6501411446561789, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9709958416405922, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.0034458888885259276, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2260924315024877, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9758122700063473, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8534776421699697, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4323246613226135, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7761097154250454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8076911964041913, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6187307863105544, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.979901285710165, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4334454334929707, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5747618805369251, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8347091600948902, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3252166724445615, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0782966009334223, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7069538984917705, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8002642162936349, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8105040639388472, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6253558217012447, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6501411446561789, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.19152724848629293, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.36376056792947575, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.083494191051861, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9758122700063473, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0900675950342076, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.676975721575375, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7614052380032863, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2717130056002863, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.059834792841154893, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.19388682789954897, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07974100783994231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.026039765115196456, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.529166542765313, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6307017714260785, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4005796225314906, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.49492543040448134, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6355380252139048, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6571184429316873, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5798583125876922, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.28765893880051824, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.19152724848629293, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6259437576272646, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2260924315024877, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9758122700063473, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0544250813193843, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7024382857411966, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7614052380032863, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8076911964041913, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3767389546209137, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3977766913318871, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4334454334929707, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5747618805369251, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8347091600948902, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2068887139305331, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4329287054778517, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7069538984917705, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8002642162936349, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.19488429101161575, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6253558217012447, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6501411446561789, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5203785597788377, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3603082615895899, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.081395278240977, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.017852257024657092, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8534776421699697, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7975893747706073, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7614052380032863, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8076911964041913, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5946159088545016, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2868957886384619, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4334454334929707, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5747618805369251, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8347091600948902, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3252166724445615, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5529932831497785, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.701467066454464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8002642162936349, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5683577372059228, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.43639370045657766, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6501411446561789, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.19152724848629293, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.603515574591927, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.081395278240977, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0924270695052556, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1215951056456244, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7415846267336423, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7614052380032863, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3319451646561276, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.059834792841154893, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08050652588849838, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07974100783994231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07448460813316227, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08339198160756106, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3074436967844463, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4005796225314906, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.49492543040448134, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6466454229845132, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5463201289235546, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1800699405145602, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5175363562541091, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.31737013906310474, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1697036820381541, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2260924315024877, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9758122700063473, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8534776421699697, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.12194501899928867, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.46841061083192564, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1050685504743485, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6187307863105544, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2868957886384619, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4334454334929707, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.11900756562735215, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3834300661528264, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.552024624594678, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4005796225314906, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3881214871095531, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7209082350677887, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5683577372059228, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.39738773875639766, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.15813481015641168, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.19152724848629293, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.36376056792947575, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.083494191051861, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3173730359152964, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0900675950342076, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.082360678469686, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7614052380032863, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.752922746370452, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6187307863105544, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2868957886384619, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07974100783994231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13122066642131314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1422658127338044, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3252166724445615, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4005796225314906, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7069538984917705, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3172104614640228, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5463201289235546, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.11301062154540409, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.28765893880051824, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.19152724848629293, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.36376056792947575, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.0535300713267213, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9758122700063473, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2727644929035817, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7975893747706073, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7761097154250454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5197564035077745, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6187307863105544, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2835760041691494, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4334454334929707, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5747618805369251, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6276741403695036, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3252166724445615, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4005796225314906, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7069538984917705, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.12509569069131715, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8905718700223042, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2487505304614692, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.25307427996176773, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.19152724848629293, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.14737282753608438, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.313417589509649, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9758122700063473, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1410267874077538, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.240439626054552, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7614052380032863, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1748688835403003, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.059834792841154893, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2593790364086188, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07974100783994231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5071423148563607, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.49743870290376496, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3074436967844463, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4005796225314906, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.49492543040448134, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.448328845381892, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5463201289235546, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5798583125876922, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2624403356026313, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.19152724848629293, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1480556718364887, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2260924315024877, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5533625789576034, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5401973889237084, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8730162092106412, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7614052380032863, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3319451646561276, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2256298300158572, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08050652588849838, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07974100783994231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5747618805369251, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.39881134821560943, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3252166724445615, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0516351312735015, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.49492543040448134, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6466454229845132, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8105040639388472, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5798583125876922, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6501411446561789, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.19152724848629293, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1480556718364887, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.081395278240977, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9758122700063473, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5401973889237084, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.676975721575375, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9710648290541724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.001770336797036, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.059834792841154893, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.19388682789954897, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07974100783994231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2455439609898975, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6889456516203022, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3074436967844463, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4005796225314906, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3861942529388309, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6466454229845132, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5463201289235546, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5798583125876922, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1428499315207427, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.034175576261133045, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1480556718364887, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2260924315024877, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23646570356411745, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3054437505487213, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7975893747706073, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7614052380032863, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8076911964041913, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6187307863105544, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.049495338902383446, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.109706327386244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5747618805369251, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6276741403695036, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.4127953073705988, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4005796225314906, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7069538984917705, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9300111076483526, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8105040639388472, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6253558217012447, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8197928426198691, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.19152724848629293, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.36376056792947575, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.498439689156289, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5533625789576034, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8534776421699697, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.29637349562089277, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7848944118972232, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3319451646561276, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.059834792841154893, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08050652588849838, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4334454334929707, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07448460813316227, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.42748099228656145, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3074436967844463, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2607250412043374, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7069538984917705, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6466454229845132, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5683577372059228, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5798583125876922, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.28765893880051824, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.48007234538082244, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7780860402655891, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15617303783439024, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.790739737574357, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0193519172533503, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.115312195778297, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9728376941949943, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.575928493841063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.12062500871842657, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5496068105506453, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7427262315567197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7017088001044496, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9166201352662662, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3761918762212417, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6057669259850842, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.713682269853847, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.8792548254578185, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.00958153238526415, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3809463790411436, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2916193450887108, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.13042361846396172, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3301855907660518, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6069322232847617, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2415782059318523, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.990729669037984, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.96780691531299, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8942435086926868, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.575928493841063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.04894896271523008, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.44028907653935523, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8033008327088611, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7017088001044496, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3628980976051162, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3761918762212417, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6057669259850842, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.232115393593125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.626028950215851, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.41998165350868655, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3809463790411436, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2916193450887108, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7446624708335083, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0363181341345267, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8199928725400704, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5166642816236582, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.191798072014383, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.115312195778297, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9728376941949943, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7825545313976661, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4100024643048879, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5496068105506453, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8033008327088611, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3199877457451992, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1318498118584923, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3761918762212417, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6057669259850842, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.713682269853847, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.8792548254578185, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0315101153137778, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5344104379605263, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2916193450887108, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9848803451482504, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3136872641646742, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5849905345448836, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2415782059318523, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8766527047905919, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.4182601941186843, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3059755247061728, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.708134296082404, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.04894896271523008, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.606976729818977, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8033008327088611, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0571477671260616, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.26217512809510585, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4330545284171521, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8227812522741238, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.713682269853847, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.1108785242618247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3669039539794974, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.260862026867879, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.47599210820600407, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2413788954860978, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.822634701281788, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3829045781600655, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6836285671199687, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9429241344772616, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.115312195778297, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9728376941949943, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.43542549377946704, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.12062500871842657, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5496068105506453, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7427262315567197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.48821862454178167, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2586949541463754, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3761918762212417, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6057669259850842, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.5470442073684874, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5407525836165357, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.21642974237198503, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6237547631035303, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2916193450887108, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2585013700199362, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3301855907660518, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6069322232847617, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6836285671199687, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9429241344772616, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.36021767843841, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9728376941949943, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8395379514899439, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.42148272993022645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5496068105506453, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.08386322382310285, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9995395796823735, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1395653543172735, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.044821215218050214, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.13398553399571111, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.5470442073684874, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.630676960072578, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.474292918930611, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6448666103880599, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0317832942706855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.13042361846396172, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3301855907660518, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6069322232847617, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.846931326666971, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0193519172533503, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8228365389663617, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9728376941949943, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4188592734728298, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2591630942770615, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5874108821902545, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8033008327088611, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2855439516595435, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9166201352662662, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7911822092075801, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6057669259850842, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.4251357883997837, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.389165623891253, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.17088698069778488, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5344104379605263, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2916193450887108, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.696763114805, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3301855907660518, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6069322232847617, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.790739737574357, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0193519172533503, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.115312195778297, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.2420906258468576, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.575928493841063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.12062500871842657, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5496068105506453, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.90229622957072, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7017088001044496, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9166201352662662, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3761918762212417, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.260033826593339, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.5836756175702797, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.8792548254578185, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.27205541439366393, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8903561104336539, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2916193450887108, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.13042361846396172, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6197073156744102, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6069322232847617, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.009069854892830742, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8766527047905919, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.4182601941186843, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9728376941949943, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.708134296082404, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.12062500871842657, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5496068105506453, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7427262315567197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0571477671260616, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6437592936249923, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.353072333258191, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.21644958237515805, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.713682269853847, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.154645393167204, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7464958256235164, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6272012856324356, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2916193450887108, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.13838659430525085, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3301855907660518, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5531461646541685, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5166642816236582, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0193519172533503, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.115312195778297, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0936419102653665, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.708134296082404, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18553544774985675, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5874108821902545, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8033008327088611, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1583154010218488, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4903691964233416, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19710038029034554, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6057669259850842, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.713682269853847, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.389165623891253, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.00958153238526415, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5344104379605263, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4696605520750963, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5158060561579778, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2862089143585536, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6093252281890923, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.790739737574357, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8766527047905919, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.4182601941186843, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9728376941949943, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.575928493841063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.12062500871842657, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.16192763346174066, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8033008327088611, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7017088001044496, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.26217512809510585, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5818927049894621, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.21644958237515805, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.713682269853847, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.1108785242618247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.002590787856072, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0249649498646272, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2916193450887108, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.25647361719596184, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.37829851349548727, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.23766515950888334, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2415782059318523, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.990729669037984, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.115312195778297, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1793733658025194, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.575928493841063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3800629796265108, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6036196061962495, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8033008327088611, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.607622906228456, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6987697630295764, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3761918762212417, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6885309225278156, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.232115393593125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.095945980821387, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3669039539794974, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.560453764427151, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2916193450887108, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4749381005901764, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.557543953895354, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2890415376778418, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9871148968188486, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5368120062233439, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.7568193658947813, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3059755247061728, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.17501013060798332, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.04894896271523008, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.16192763346174066, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8647714962916658, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0571477671260616, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.26217512809510585, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5818927049894621, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.06490425783563755, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.713682269853847, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.1108785242618247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08609811261678613, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.260862026867879, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.47599210820600407, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4749381005901764, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.822634701281788, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.08266334462760619, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6836285671199687, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4137813370915326, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.075541757601831, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7200686399748093, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.06744668157784806, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.12062500871842657, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5496068105506453, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7427262315567197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.48821862454178167, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9166201352662662, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7943187832473992, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6057669259850842, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.5470442073684874, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.112405647771111, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.21642974237198503, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8861118234168524, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.33635004729593476, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.13042361846396172, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3301855907660518, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6069322232847617, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2415782059318523, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8766527047905919, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.1010389157879454, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.173083421198126, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.708134296082404, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.04894896271523008, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2668581512998738, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2313863316794516, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8586489856328896, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08750870485714568, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5287174281243335, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.21644958237515805, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.713682269853847, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.1108785242618247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.27727174024168955, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.937852610149426, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.47599210820600407, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4749381005901764, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2457294898601339, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.23766515950888334, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6836285671199687, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8766527047905919, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.115312195778297, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.450697356327463, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.575928493841063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.04894896271523008, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5496068105506453, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6659838926513941, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0571477671260616, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9166201352662662, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4439761765282495, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.21644958237515805, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.5470442073684874, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.7712294325912534, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3669039539794974, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6237547631035303, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2916193450887108, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.15642087789984244, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.822634701281788, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.23766515950888334, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.790739737574357, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0193519172533503, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.115312195778297, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9728376941949943, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2401882768867247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.12062500871842657, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5496068105506453, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7427262315567197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7017088001044496, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9166201352662662, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3761918762212417, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41050783922462075, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.713682269853847, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0427568234220836, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.21642974237198503, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6237547631035303, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2916193450887108, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.13042361846396172, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7640986596779886, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6069322232847617, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2415782059318523, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8766527047905919, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.4182601941186843, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3059755247061728, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.708134296082404, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14853387808178808, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.16192763346174066, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8033008327088611, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0571477671260616, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.26217512809510585, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5818927049894621, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.21644958237515805, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.713682269853847, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.1108785242618247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3669039539794974, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.500117444427246, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.47599210820600407, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4749381005901764, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.822634701281788, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.20952843483593203, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.23078609668144, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1688227463759158, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.369782091238267, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9728376941949943, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.575928493841063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.12062500871842657, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5496068105506453, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.16398217679894567, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13899371032295005, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9166201352662662, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3761918762212417, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6057669259850842, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.5470442073684874, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.630676960072578, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.21642974237198503, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5716372188694308, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2916193450887108, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.13042361846396172, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3301855907660518, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6069322232847617, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2415782059318523, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.990729669037984, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.115312195778297, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.4844736661118745, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.575928493841063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5057006296195219, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5718741219932147, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7427262315567197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.0537963647619444, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.26217512809510585, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3761918762212417, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3871719162505427, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.232115393593125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.700186610306314, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3669039539794974, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8909516861592974, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2916193450887108, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4749381005901764, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3301855907660518, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.10800366049799823, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6836285671199687, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6258017890454977, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.115312195778297, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8942435086926868, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5727830270859366, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.12062500871842657, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6036196061962495, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8033008327088611, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.46024394567554183, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9166201352662662, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3761918762212417, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6057669259850842, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.930794862516306, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.630676960072578, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.21642974237198503, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7400848548367558, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.239177040269958, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.13042361846396172, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3301855907660518, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8199928725400704, enabled: true}
species:
  - id: 3
    best_fitness: 10
    last_improved: 5
    created: 0
    members: [9900, 9901, 9902, 9903, 9904, 9905, 9906, 9907, 9908, 9909, 9910, 9911, 9912, 9913, 9914, 9915, 9916, 9917, 9918, 9919, 9920, 9921, 9922, 9923, 9924, 9925]
    representative:
      id: 9819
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
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.32323174900057317, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.7515217199761771, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.8986692673497296, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.4979242221594689, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.6635324806845964, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.3681772877895, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.07984231399063169, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.6135197561200196, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.7229840711482391, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.9281818433302099, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.2976439661599468, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.47648318022294656, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.7275105878930386, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.771402111561866, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.16811040776050534, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.23784806464470487, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.295942708249471, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.7565228739554748, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.8477058603925641, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -3.2158051439448037, enabled: true}
  - id: 93
    best_fitness: 10
    last_improved: 87
    created: 67
    members: [9926, 9927, 9928, 9929, 9930, 9931, 9932, 9933, 9934, 9935, 9936, 9937, 9938, 9939, 9940, 9941, 9942]
    representative:
      id: 9833
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.4959817052257076, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.4105770121353501, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.2308443541281418, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.48030200739493045, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.1849219039523575, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.3960221271791687, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.37313658874019456, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.5108519031734842, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -3.8524211780155837, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.07343859175220983, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.4787956834748612, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 3.036119640246632, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.1439729334206925, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -3.2004692993266968, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.6595122099252558, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.653957514889994, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.3406903078236194, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.18613088467171737, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.539171849748736, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -3.4929313403724316, enabled: true}
  - id: 104
    best_fitness: 10
    last_improved: 92
    created: 82
    members: [9943, 9944, 9945, 9946, 9947, 9948, 9949, 9950, 9951, 9952, 9953, 9954, 9955, 9956, 9957, 9958, 9959]
    representative:
      id: 9853
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.57811520522318, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.9374958230299459, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.69804932085019, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 3.205865499972459, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.754878213681142, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.2710802540354356, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.0488574864216906, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.6323600805841623, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.8593856715483947, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.7282168308849042, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 4.046914807379195, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.9095669876720659, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.5897170260566247, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.8770840380008518, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.25994445129881427, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.08910713193234832, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.9303049324568597, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.7183399402028396, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -4.157438499076299, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.4005131727433177, enabled: true}
  - id: 109
    best_fitness: 8.286470955318672
    last_improved: 93
    created: 87
    members: [9960, 9961, 9962, 9963, 9964, 9965, 9966, 9967, 9968, 9969, 9970, 9971, 9972, 9973, 9974, 9975, 9976, 9977, 9978]
    representative:
      id: 9872
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.5533625789576034, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.5401973889237084, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.6811206190916366, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.6084133008899923, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.2079160205056656, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.059834792841154893, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.2868957886384619, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.07974100783994231, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.07448460813316227, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.08339198160756106, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.6925464163030828, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.4005796225314906, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.7069538984917705, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.6355380252139048, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.07676859568716121, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.5798583125876922, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.5175363562541091, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.19152724848629293, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.8079118038009503, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.083494191051861, enabled: true}
  - id: 111
    best_fitness: 8.375803246125079
    last_improved: 95
    created: 90
    members: [9979, 9980, 9981, 9982, 9983, 9984, 9985, 9986, 9987, 9988, 9989, 9990, 9991, 9992, 9993, 9994, 9995, 9996, 9997, 9998, 9999]
    representative:
      id: 9879
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.790739737574357, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.0193519172533503, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -4.115312195778297, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.9728376941949943, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.575928493841063, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.12062500871842657, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.5496068105506453, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.7427262315567197, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.7017088001044496, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.9166201352662662, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.3761918762212417, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.6057669259850842, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -2.713682269853847, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.8792548254578185, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.00958153238526415, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.3809463790411436, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.2916193450887108, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.13042361846396172, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.3301855907660518, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.6069322232847617, enabled: true}
champion:
  fitness: 10
  generation: 2
  genome:
    id: 295
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4208138500745642, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.25313945333688637, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8986692673497296, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3480296052568682, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5115355104113213, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3045914855170131, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5897269452873901, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9373755868045746, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.015872332834976688, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.44889918633705583, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2976439661599468, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.48311435505136147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5670902458938152, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8526994052800432, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4996945930405473, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7077678136492588, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.371300242308954, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3047064447301684, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8962577375330993, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5230805472821626, enabled: true}
history:
  - [0, 0.21086995552248972, 0.002271110888016543, 0.02100567921290847, 0, 88, 4, 6, 20, 0]
  - [1, 0.6554820994566741, 0.012987018415597615, 0.07742433297788599, 0, 130, 5, 6, 20, 0]
  - [2, 10, 0.16967841111568038, 1.077122652526994, 0, 295, 5, 6, 20, 0]
  - [3, 10, 0.30151888970735147, 1.369013491108586, 0, 300, 3, 6, 20, 0]
  - [4, 10, 0.4884557127179469, 1.6445589317509888, 0, 400, 4, 6, 20, 0]
  - [5, 10, 0.8615161692761825, 2.255915189491749, 0, 500, 3, 6, 20, 0]
  - [6, 10, 0.7983238303413885, 1.913180762468422, 0, 600, 4, 6, 20, 0]
  - [7, 10, 0.9864899907598368, 2.3001618969979276, 0, 700, 3, 6, 20, 0]
  - [8, 10, 1.5689744419138376, 2.417223438088517, 0, 800, 6, 6, 20, 0]
  - [9, 10, 1.5099157474706566, 2.4054407152970803, 0, 900, 5, 6, 20.01, 0.01]
  - [10, 10, 1.352237620163256, 2.2206709309426933, 0, 1000, 5, 6, 20.01, 0.01]
  - [11, 10, 1.2397258918715452, 2.336168694738823, 0, 1100, 8, 6, 20.07, 0.06]
  - [12, 10, 1.4269646663033617, 2.551138225408236, 0, 1200, 9, 6, 20.09, 0.07]
  - [13, 10, 2.071779357378378, 2.8773743682260022, 0, 1300, 6, 6, 20.04, 0.02]
  - [14, 10, 1.6042112229997487, 2.526216408160496, 0, 1416, 7, 6, 20, 0]
  - [15, 10, 1.5649810528165224, 2.4860720590431513, 0, 1524, 7, 6, 20, 0]
  - [16, 10, 1.6956110281328869, 2.495090178281737, 0, 1631, 6, 6, 20, 0]
  - [17, 10, 1.644447010532261, 2.6788725883275704, 0, 1721, 7, 6, 20, 0]
  - [18, 10, 1.413849014869925, 2.1547402611740307, 0, 1800, 6, 6, 20, 0]
  - [19, 10, 1.9412384394847557, 2.617821961489657, 0, 1900, 7, 6, 20, 0]
  - [20, 10, 1.763707864862428, 2.48919979454425, 0, 2000, 6, 6, 20, 0]
  - [21, 10, 2.318433847991665, 3.0084789188356704, 0, 2100, 7, 6, 20, 0]
  - [22, 10, 2.197661383733522, 2.7986794673519664, 0, 2200, 7, 6, 20.01, 0.01]
  - [23, 10, 2.0836024928095886, 3.2166104864550813, 0, 2300, 7, 6, 20, 0]
  - [24, 10, 1.4268268571721356, 2.6240834137124827, 0, 2400, 5, 6, 20, 0]
  - [25, 10, 1.8854340830486798, 2.752552597692711, 0, 2500, 6, 6, 20, 0]
  - [26, 10, 2.071339662712466, 2.7068057568228947, 0, 2600, 5, 6, 20, 0]
  - [27, 10, 2.0234144713493563, 2.8303942014407832, 0, 2700, 5, 6, 20, 0]
  - [28, 10, 2.1770481782869813, 3.0534610252083603, 0, 2800, 7, 6, 20, 0]
  - [29, 10, 1.7104865984997857, 2.5328593241380983, 0, 2900, 5, 6, 20, 0]
  - [30, 10, 1.702108164804238, 2.734927433117472, 0, 3000, 5, 6, 20, 0]
  - [31, 10, 1.621336617518353, 2.702395699767641, 0, 3100, 6, 6, 20, 0]
  - [32, 10, 1.872043230076912, 2.8833680914064286, 0, 3200, 8, 6, 20, 0]
  - [33, 10, 1.4181074804304732, 2.48620530664192, 0, 3300, 9, 6, 20, 0]
  - [34, 10, 1.9167458467820708, 2.6004601603583826, 0, 3400, 11, 6, 20, 0]
  - [35, 10, 2.1214601429871407, 3.0275757617735835, 0, 3500, 9, 6, 20, 0]
  - [36, 10, 1.5420938016639574, 2.3746280209347304, 0, 3600, 9, 6, 20, 0]
  - [37, 10, 1.924197309624975, 2.8572388443205234, 0, 3700, 9, 6, 20, 0]
  - [38, 10, 1.7666205779666706, 2.727041919203665, 0, 3800, 10, 6, 20, 0]
  - [39, 10, 1.9562652506366915, 3.0126421039149047, 0, 3926, 11, 6, 20, 0]
  - [40, 10, 2.1681615216860877, 3.0080658039361925, 0, 4017, 9, 6, 20, 0]
  - [41, 10, 1.9737935005515796, 2.971548563086265, 0, 4100, 10, 6, 20, 0]
  - [42, 10, 2.2081707049265145, 3.0273403226643327, 0, 4200, 10, 6, 20, 0]
  - [43, 10, 1.546191300623825, 2.7532281579117437, 0, 4300, 10, 6, 20, 0]
  - [44, 10, 1.819714799060824, 2.8727400095219253, 0, 4400, 9, 6, 20, 0]
  - [45, 10, 2.0738248822838927, 3.0478506987539933, 0, 4500, 11, 6, 20, 0]
  - [46, 10, 2.9730503423387837, 3.293213244903753, 0, 4600, 9, 6, 20, 0]
  - [47, 10, 2.705864955465502, 3.4088996295379843, 0, 4700, 9, 6, 20, 0]
  - [48, 10, 2.368668404905568, 3.310953676007422, 0, 4800, 8, 6, 20, 0]
  - [49, 10, 2.3249627164413544, 3.236871252423395, 0, 4900, 11, 6, 20, 0]
  - [50, 10, 2.9436064379314555, 3.448899514283372, 0, 5000, 10, 6, 20, 0]
  - [51, 10, 2.585815480057505, 3.2126629502044404, 0, 5100, 9, 6, 20, 0]
  - [52, 10, 3.1249470866183713, 3.5798921430281956, 0, 5200, 10, 6, 20, 0]
  - [53, 10, 2.5693657555289344, 3.2615356641705575, 0, 5300, 10, 6, 20.01, 0.01]
  - [54, 10, 2.7889143054051573, 3.2365198159625477, 0, 5400, 8, 6, 20, 0]
  - [55, 10, 2.91142294674154, 3.3069681450008224, 0, 5500, 9, 6, 20, 0]
  - [56, 10, 2.9335230556487426, 3.5102645282166596, 0, 5600, 9, 6, 20, 0]
  - [57, 10, 2.258598220101865, 3.234470702422603, 0, 5700, 10, 6, 20, 0]
  - [58, 10, 2.6855001169232278, 3.213499138355264, 0, 5800, 8, 6, 20, 0]
  - [59, 10, 2.552866854080354, 3.347806787265694, 0, 5900, 8, 6, 20, 0]
  - [60, 10, 2.805325199396006, 3.3718023133482116, 0, 6000, 8, 6, 20, 0]
  - [61, 10, 2.5833790624203656, 3.3584232420054203, 0, 6100, 9, 6, 20, 0]
  - [62, 10, 2.066179438676536, 2.7993813862264685, 0, 6200, 5, 6, 20.01, 0.01]
  - [63, 10, 1.7298887373423835, 2.6087690446988177, 0, 6300, 8, 6, 20, 0]
  - [64, 10, 2.541732836108642, 2.7683040800025283, 0, 6400, 8, 6, 20, 0]
  - [65, 10, 2.1063579710565525, 2.74868318822801, 0, 6500, 11, 6, 20, 0]
  - [66, 10, 1.92222538571431, 2.7408404311046235, 0, 6600, 9, 6, 20, 0]
  - [67, 10, 1.7909437751498802, 2.643852052950248, 0, 6700, 9, 6, 20, 0]
  - [68, 10, 2.0400197797617934, 2.707570210887247, 0, 6800, 9, 6, 20, 0]
  - [69, 10, 2.565433986131048, 3.0294993750207526, 0, 6900, 10, 6, 20, 0]
  - [70, 10, 2.447765503809861, 3.018099836851155, 0, 7000, 9, 6, 20, 0]
  - [71, 10, 2.2194320131528085, 3.053905677853912, 0, 7100, 8, 6, 20, 0]
  - [72, 10, 2.58688377896563, 3.0102688360098435, 0, 7200, 7, 6, 20, 0]
  - [73, 10, 1.8647204788303104, 2.6519163779489574, 0, 7300, 6, 6, 20, 0]
  - [74, 10, 2.419685571154836, 2.7906691328849487, 0, 7400, 8, 6, 20, 0]
  - [75, 10, 2.3741886220111494, 3.140940822225497, 0, 7500, 7, 6, 20, 0]
  - [76, 10, 1.9792681089761308, 2.965242784571773, 0, 7600, 8, 6, 20, 0]
  - [77, 10, 1.7686778463790267, 2.938133634455812, 0, 7700, 8, 6, 20, 0]
  - [78, 10, 1.9689171398892982, 2.795832030895105, 0, 7800, 6, 6, 20.01, 0.01]
  - [79, 10, 1.6760478034372306, 2.7838750413907474, 0, 7900, 8, 6, 20, 0]
  - [80, 10, 2.193652644188094, 3.1815443272828023, 0, 8000, 8, 6, 20, 0]
  - [81, 10, 2.2781564098201064, 3.033375883280877, 0, 8100, 7, 6, 20, 0]
  - [82, 10, 1.8048735780954264, 2.721051626869765, 0, 8200, 10, 6, 20, 0]
  - [83, 10, 1.7405412802315754, 2.8586915321315995, 0, 8300, 8, 6, 20, 0]
  - [84, 10, 2.136067711575834, 3.2409486258811993, 0, 8400, 9, 6, 20, 0]
  - [85, 10, 2.0273516688837763, 3.020801426124202, 0, 8500, 8, 6, 20.01, 0.01]
  - [86, 10, 1.886816484175308, 2.830311053629804, 0, 8600, 7, 6, 20, 0]
  - [87, 10, 2.1738758555401088, 3.1295241118782577, 0, 8700, 8, 6, 20, 0]
  - [88, 10, 2.748238146771429, 3.432991925798349, 0, 8800, 9, 6, 20, 0]
  - [89, 10, 1.565253307509044, 2.6958704936459115, 0, 8900, 7, 6, 20, 0]
  - [90, 10, 1.9604274863789934, 2.9715707016184245, 0, 9000, 10, 6, 20, 0]
  - [91, 10, 1.6974211617777342, 2.7800266595035352, 0, 9100, 7, 6, 20, 0]
  - [92, 10, 1.995212686143079, 2.9084435652356158, 0, 9200, 6, 6, 20, 0]
  - [93, 10, 2.5088798254372078, 3.456069726544607, 0, 9300, 6, 6, 20, 0]
  - [94, 10, 2.0438000078211784, 3.0585155877562493, 0, 9400, 6, 6, 20, 0]
  - [95, 10, 2.4777999301989975, 3.2053536758580297, 0, 9500, 7, 6, 20, 0]
  - [96, 10, 1.7193946069591777, 2.7112097261842387, 0, 9600, 8, 6, 20, 0]
  - [97, 10, 2.065501921153945, 3.002744525953804, 0, 9700, 6, 6, 20, 0]
  - [98, 10, 2.4024785745200754, 3.0792977274043265, 0, 9800, 5, 6, 20, 0]
# checksum fnv1a64 a3a854579b37cb8e
