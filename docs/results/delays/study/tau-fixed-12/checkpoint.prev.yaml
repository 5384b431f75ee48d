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

rng: 2709027645998070425 5445528705588026352 7926197083838275357 3025627608425408170 17710656350721704419 17341067799184483319 5934634115253261791 3764767228587341153 5282106999334201215 869987074210587653 1838341627777556106 16819569868732402292 11259361041135501009 2008712012088834940 3044180878665736834 4237210386444989478 5673051559059169978 8827389220962387312 9776156027052140801 10864113924308928131 5985602894728781449 5982827430643941406 1119657254756821366 4704611815593590804 15751254377594208767 17655209161100721129 7677786697074833892 14289068288805970136 13740974489045435597 8505448949915964148 13899166998627331916 3704570754029245282 7882293170071092411 9814621107064127281 9225830243858213900 7621888522347530600 13371973847285537589 14892040889743361472 2317231230657952968 7713662990981042686 4802999172433085760 13298876564521606989 13556769695957211004 4179198498750996819 2388975804049544667 17077350503262556841 656345297534602805 2936678923826200142 11648276311843573383 4156800028918050037 481863762928085031 9817848925184848548 13228259289273217689 8338537901684826867 15345174715739247057 1366541139007376870 10063272325631238508 11585602238360508688 3745657709450936242 2960345569651715946 4230022678288358353 18221582947208293739 11855849909350437691 2750840011615229505 4535401470565997918 1281546595401346667 10596972116128217579 6173664005318175521 535308498462331931 13885173583452453420 10092421520123614455 3893333653264558224 1479780748067373150 11465900296133421736 8020085800099598951 13852113195327331905 10995561399893658393 14666781020275214558 16104425382653714607 16208867908208313315 13834873311887312342 8048633659919451812 10100834460750189115 4984843502520093691 9973829106302517914 3269817706695506089 8825575439167798397 15431656502649480126 5797438175267773067 151686680021959594 1788469222784443042 818878798288934589 9610133019468579380 11921479797121203989 2826289693622537453 2576668768571291325 15171919936783502346 13964732730005545937 1562237885893879885 6578998176203093682 2656919824371741215 16516134986249606811 14914304170735812868 12422087788892218589 4425955024610068389 10924795429102039350 17158952305909145305 12922933893273680987 14651301161035104530 17921278729306977443 11913777710110437377 7991337904597037680 12270173533116574786 1772186129181000827 277009617644651290 7051417421243909694 9033226328864088470 16445605748905887737 3841884697330534623 17263744769834587064 9359058089294885563 121730812571883007 14242422775491169028 8945144272336399955 1980616727163218574 17704290177200071948 362997221260433150 5994504628994002997 16577162952055941113 1697455477952171201 3574152137705550467 17379033014873055816 11041499076591127307 8045003865410041861 13454520114457906056 1057937337710467310 12398063140298071443 15383084560289773699 8911893597786941469 15617803541139655412 10260781677701224179 15307129981086328609 18131863434448823932 9658749054042854489 2333190545271957925 14491533765118478992 16607566722882102920 8018190398756450942 17379206094725523466 3801507493891379802 14723265230264321580 2196021565243777091 991679640151898650 2527595359495015091 8066068368274665305 14016883888992780718 5794963257690966357 13970832579246506179 6618713697235595173 10831059822248622148 2614616702084638836 15277784673225901277 6908114843793347803 17715298397754236584 11477184797771929578 15310474697062914361 599068521229329417 17924534234164189238 16881755866208609494 4006898096884125174 10258615977629130192 10310626513472741846 7417985088608481122 4722795432867919210 16894246676653010181 8991530983857441949 2105575488583228352 2517923796056890690 15759000189602793808 9561636916063660528 15181979879078832691 15591015811010975309 1022478909569281367 5745365037404488536 16977076350140634011 7678680830162390906 17018565648881567754 6135644348766076679 6002552786289954309 13262745767215238659 5315363825074230180 14664471215026086613 5238608873968712111 15613930767056325463 13788753367747576263 12610777498884116979 17352023057778729739 12398729767847659048 4619015915205519644 4994803266078888940 14248297154649653307 3505182149164658276 3620738077908272434 16455501063587762931 17756028729717103554 2011883754792082218 14533544890690326661 9497625490572137479 5049840011785105395 421174983420297681 12424570279005154764 4994890461507328214 10344296508783249519 15315383915162638155 3707478583218904723 15771902183244057955 11850566396370857770 5062920541451202686 11246772775514975184 2894094192642363677 12779358740760157327 17584394886088021843 3785297596430857028 11168298479566133275 15787060206376423689 11652176574501397012 17195857292691160943 14493561764371099063 2999211588288382114 1650632002100801166 14319194798799612121 11081498043455276668 18248115929542334689 14191218779612892392 6889142498813056190 17098594227144364996 15793952007697672075 18065712773191976615 3864657141330308128 4797497967365934283 9225005824236290762 18434795743423357937 7400953905675080964 126846075281713196 17807401787616812765 17869085531433337229 1903267248261098218 429587617316548499 15195385632028830743 1612812623430853030 13609211426587391569 390020881614324929 10522155794620427452 13356947049909840998 18261103001964014243 9137793326896599527 6079743518341324635 10639501274898122394 4228054847318964492 9366502786056458087 1537993134754997607 1080351432624532908 12408362241231747954 4686851940667744499 7795474295150278697 4954325869753893776 16515627266776860176 197207124056479694 8272809095120326091 16675470584299887646 1487402558976556496 2102023363066322647 8987975300354845148 7109840793634107393 13811978701076644716 5340229273173849494 3266617797557415508 15748910759115919970 10118759918751179130 4588488612472282663 8734308309965223238 17395066471209343455 16851041681842354031 9570014949638709592 17873486034162297454 312399549009933235 8475504359280262481 4001324020004718787 8989874136605638739 5179168924554889586 2209314074025189141 344909040055058526 10167515881518476556 12545033289764810337 1810956892640963750 13297409102657868879 1579777400164197987 16796609632675100177 12053054474210176701 16996029455439735526 14672848448578720264 6405266139232752055 9614357462485647773 14485446121529709987 2928743488404152018 11433898697983091437 14782144451209865764 2725233463119162567 8003405046291564238 3185958428088894686 173262628514144199 8306174986677069067 204
next_genome_id: 10000
next_species_id: 197
threshold: 6
innovations:
  next_node: 15
  next_innovation: 32
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 12, 26], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 10, 22], [1, 13, 28], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 9, 20], [3, 11, 24], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 14, 30], [9, 7, 21], [10, 7, 23], [11, 6, 25], [12, 6, 27], [13, 5, 29], [14, 6, 31]]
  splits: [[0, 6, 12], [1, 5, 13], [1, 7, 10], [3, 6, 11], [3, 7, 9], [4, 6, 14]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.39555420215502457, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6258531742304398, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.849697655120287, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7760789415773968, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.0165142055911, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1966599438075383, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5410059048450016, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8223795283515062, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3831272918533932, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6938049951223366, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1341023983105085, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3231654695401127, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0866449092071884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.369671311648747, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.5460201328756065, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2348258371588927, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.10938644142882, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.31406614729850046, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.5556242910621747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.04157875168883762, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2574519147411519, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6224581201680246, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.1454192754456445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7760789415773968, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.0165142055911, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5083468961411814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.524201587490804, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4895692670844722, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5188034739643109, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6938049951223366, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1341023983105085, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1375124918835344, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0866449092071884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.369671311648747, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.9245984786213386, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.581512431344692, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.596354684258786, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7887746935869381, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.121673269949387, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.30702735690889293, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.39555420215502457, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2570527824786883, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.849697655120287, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6822433018366186, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.0165142055911, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0588109159578623, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8445942306185411, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.35785864142984675, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3995419032199087, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.34145793970604, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4981265856639592, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3231654695401127, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0866449092071884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9284652225459142, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.278163128223429, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2348258371588927, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.10938644142882, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.21267835676138014, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.9293200136233177, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.04157875168883762, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.39555420215502457, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6327438540967633, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.1454192754456445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7760789415773968, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.0165142055911, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1395578382751457, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.18880580282250914, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8223795283515062, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3831272918533932, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.757273002828015, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1341023983105085, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.335729411015137, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0866449092071884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.369671311648747, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.3771357330044687, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2348258371588927, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.10938644142882, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.31406614729850046, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1003331192182464, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.13445635303241948, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.39555420215502457, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1980777305465718, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.1454192754456445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6822433018366186, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.0165142055911, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4033635106585195, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5693919156700038, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.434517218894851, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3995419032199087, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.551496636300439, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0854687405592676, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1375124918835344, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0866449092071884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.369671311648747, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.5059954997245732, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9392386623110682, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1641987417077342, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.21267835676138014, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.121673269949387, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07103690697390148, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7265567223732705, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1980777305465718, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.088451453644866, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4517593942959162, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.732584991332888, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.060163562018496985, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2636567037902369, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.434517218894851, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3995419032199087, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.932904978246352, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9140638046100016, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1375124918835344, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0866449092071884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.369671311648747, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.5059954997245732, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9392386623110682, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6993504340937533, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.21267835676138014, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.121673269949387, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2953650380751053, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2574519147411519, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1980777305465718, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2380608529928827, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.038097238079714, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.0165142055911, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6517914375933158, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1917849287510125, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.434517218894851, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3995419032199087, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6435566832031814, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0854687405592676, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.27831963103497537, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0866449092071884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.369671311648747, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.5059954997245732, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5497136288577722, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4809749084144588, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7887746935869381, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.121673269949387, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.03821908821532988, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.39555420215502457, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06553996440433296, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.1454192754456445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5671053404283231, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.0165142055911, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0344401904385045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3623920976780136, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.39329313089326084, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3995419032199087, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.932904978246352, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1341023983105085, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1375124918835344, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2679749288873576, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5943422069234376, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.5059954997245732, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.387028974369598, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.2120642646093254, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7887746935869381, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0008365929761394, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.03821908821532988, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.39555420215502457, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6258531742304398, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.338719001149415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7760789415773968, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.0165142055911, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1395578382751457, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8933397289173329, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.434517218894851, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4832016187321607, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.757273002828015, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1341023983105085, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3231654695401127, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0866449092071884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.668126035189412, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.5059954997245732, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2348258371588927, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0876681662968843, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8078703386257624, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1003331192182464, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.03821908821532988, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.38222114676521945, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6258531742304398, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.1454192754456445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7760789415773968, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.671186196821447, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2509685492667852, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8933397289173329, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.434517218894851, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3995419032199087, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.103324453332404, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1341023983105085, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8625858299021587, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0866449092071884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.369671311648747, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.315510430962471, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9385796783221638, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.0826680863086535, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7887746935869381, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1003331192182464, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.03821908821532988, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.39555420215502457, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6258531742304398, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.1454192754456445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7399730251116612, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.0165142055911, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0344401904385045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8933397289173329, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.39329313089326084, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3995419032199087, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.932904978246352, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1341023983105085, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6235038988584283, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1841992546695828, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5200419840019195, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.3310299975142086, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9392386623110682, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0395017220860485, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7887746935869381, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1003331192182464, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.03821908821532988, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.39555420215502457, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.157955231672454, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.849697655120287, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7760789415773968, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.0165142055911, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1966599438075383, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8933397289173329, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.14489258729533389, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3995419032199087, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.757273002828015, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1341023983105085, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3231654695401127, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0866449092071884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.369671311648747, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.2741592626182774, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.387028974369598, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6993504340937533, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7841615402270122, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1003331192182464, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.03821908821532988, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.39555420215502457, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6258531742304398, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.1454192754456445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6525998054442695, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.0165142055911, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4033635106585195, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5693919156700038, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8223795283515062, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3831272918533932, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6938049951223366, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8830085160019538, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1375124918835344, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0866449092071884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.668126035189412, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.463062919784054, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8471092110387426, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0876681662968843, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.21267835676138014, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.121673269949387, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.04157875168883762, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9959834732640068, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6258531742304398, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.1454192754456445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7760789415773968, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4608492125156043, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1395578382751457, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1917849287510125, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7312452024134337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3995419032199087, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.757273002828015, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8883771684125481, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.335729411015137, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0866449092071884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.369671311648747, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.5059954997245732, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.387028974369598, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6993504340937533, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2590553198576404, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.121673269949387, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.03821908821532988, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.39555420215502457, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6224581201680246, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.1454192754456445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7071606971914313, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.0165142055911, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4033635106585195, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3592873953157376, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4895692670844722, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3615193919745931, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.932904978246352, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8026587041103257, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7504865055118026, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2683656038929358, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9310155545255512, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9894642691471935, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9392386623110682, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6993504340937533, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7887746935869381, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.121673269949387, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3691363343284218, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.39555420215502457, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6258531742304398, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.1454192754456445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7760789415773968, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.0165142055911, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3166902005552203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8933397289173329, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.434517218894851, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3995419032199087, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.932904978246352, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1341023983105085, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1375124918835344, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0866449092071884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2216137213287508, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7067762106641138, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.387028974369598, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5065012082127227, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7887746935869381, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1003331192182464, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.03821908821532988, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.39555420215502457, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6258531742304398, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.190618206288194, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7760789415773968, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.0165142055911, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1395578382751457, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.44050489364392864, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.434517218894851, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0126938067694202, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6938049951223366, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1341023983105085, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.335729411015137, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0866449092071884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.668126035189412, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.0257811377564785, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2348258371588927, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6993504340937533, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7887746935869381, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.18177012690969, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.04157875168883762, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4720026023795417, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.21895333058411354, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.877260491011563, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6902502731743811, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.079804476545153, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30624921091693125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.912750771900974, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5529642067188724, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.09715807038445701, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9816579263380898, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2726966543531024, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14331081747568164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2051709727757807, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.275154243127838, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.557433298769772, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1282646430418235, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.14227697603617706, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9671113913757396, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1123626563434497, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8968603145634597, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4720026023795417, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.21895333058411354, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.877260491011563, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6902502731743811, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.460774829719333, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30693925450983006, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.912750771900974, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6487341612516442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.09715807038445701, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.849753107177383, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2726966543531024, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14331081747568164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.4063224211646435, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.6411566248457095, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.557433298769772, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.15024173220631953, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.026903000547935596, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8093881154028526, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3484689138340986, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08526673015635039, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18425745183854414, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.32917168063320323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.532901046025446, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.932177574324932, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.470162586038796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30624921091693125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.912750771900974, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6733722415093386, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.16220249337671339, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6207927159253885, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4166399855244414, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14331081747568164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.076314851308786, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.040211690941142, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.6749334829087204, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.08740139270907679, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5999462107447346, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.17615655715531292, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3484689138340986, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7158925339671396, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18425745183854414, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.459434109302738, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.877260491011563, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6902502731743811, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.316870780667946, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30624921091693125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.912750771900974, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2912200755504808, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.06350421980540677, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6207927159253885, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8376006697077236, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9654855508432321, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.702816211235358, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.040211690941142, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.557433298769772, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5967498958925395, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5999462107447346, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0594261421164868, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0281687853312347, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.236056368971648, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.42257974219020866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.32917168063320323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.989076526003596, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6902502731743811, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.470162586038796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30624921091693125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.392241671016099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6487341612516442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.16220249337671339, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16351815607192544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5310842575943486, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14331081747568164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.702816211235358, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.7752787027392025, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.612352378257699, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6138183465781524, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5999462107447346, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0594261421164868, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3484689138340986, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08526673015635039, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5791942467198204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.21895333058411354, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.278736895368405, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6902502731743811, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.079804476545153, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30624921091693125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.912750771900974, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7155330015910836, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0228955338798573, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9816579263380898, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7687673359484744, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14331081747568164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2051709727757807, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.9674340382917404, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.557433298769772, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1282646430418235, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.14227697603617706, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6891059620419848, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3676553574591157, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8968603145634597, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18425745183854414, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.12928662978468036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.877260491011563, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2211440621924461, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.436857931263287, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.14398210647640652, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.912750771900974, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2912200755504808, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.06350421980540677, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6207927159253885, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8376006697077236, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9654855508432321, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4781691904451906, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.272399481318435, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.1725933211708206, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5139341829003119, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.11962143268045372, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.13393908411279104, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0281687853312347, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7158925339671396, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18425745183854414, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.12928662978468036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.0879565538312614, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6902502731743811, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.079804476545153, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30624921091693125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.912750771900974, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2912200755504808, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.06350421980540677, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6207927159253885, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8376006697077236, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9654855508432321, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.4357093146713016, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.040211690941142, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.184276646167847, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5139341829003119, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2162301240535745, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.17560573954789954, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0281687853312347, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7158925339671396, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18425745183854414, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4868941925896532, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.877260491011563, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5691174124549853, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.079804476545153, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30624921091693125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.392241671016099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2912200755504808, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3834566032511761, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16351815607192544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.0159506679012154, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1626772990383654, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.702816211235358, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.040211690941142, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 5.137208305924096, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5139341829003119, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7162924254752963, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.21036258517124698, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0281687853312347, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7158925339671396, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.42257974219020866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2416628254378306, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.877260491011563, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6902502731743811, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.470162586038796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30624921091693125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0036069997897314, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1137253965859157, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.16220249337671339, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16351815607192544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3293171788888176, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14331081747568164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.702816211235358, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.8943893064387014, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 5.436190899864546, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1282646430418235, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.602513607328023, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0594261421164868, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3484689138340986, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08526673015635039, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.918043368593125, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5654673714385651, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.877260491011563, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6902502731743811, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.523636319278105, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30624921091693125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.912750771900974, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6922702225639599, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.06350421980540677, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6207927159253885, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8376006697077236, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9654855508432321, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2051709727757807, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.954106839098522, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.2336068509111904, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5139341829003119, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.14227697603617706, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.17615655715531292, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0281687853312347, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.769701228299114, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18425745183854414, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.21374691827904288, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.877260491011563, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6902502731743811, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.771323485425292, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30624921091693125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4922224154911583, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2912200755504808, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.596187129270455, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9816579263380898, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2726966543531024, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14331081747568164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2051709727757807, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.040211690941142, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.6749334829087204, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5139341829003119, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.11651359254865315, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9671113913757396, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0281687853312347, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8968603145634597, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4720026023795417, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.21895333058411354, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.877260491011563, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6902502731743811, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.079804476545153, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30624921091693125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7391540929916736, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5529642067188724, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1038148293258159, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9816579263380898, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2726966543531024, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14331081747568164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.014231638156756, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.275154243127838, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.547269325136106, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1282646430418235, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.14227697603617706, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9671113913757396, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1123626563434497, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8968603145634597, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1723034175101894, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.17567477467177928, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6674182157073871, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.777171233180593, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.209657063258726, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.495692211815427, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3848061431770076, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9605088942760113, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5663819751639216, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.22328555103041853, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6066159427061943, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2660623923243706, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.19014786337206413, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.212618545910185, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.7719621179419693, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7098104790698305, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.18483597958379738, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2217376668305517, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.339621135601399, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2749402081490575, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9434053921324714, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.17567477467177928, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7850389703870844, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.49993819095520237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.36436239471576, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.727826971305711, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.030497455190959, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2488752579945936, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5663819751639216, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.30735726999803836, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6066159427061943, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0894776601367282, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4363433085230536, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.212618545910185, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.7719621179419693, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7098104790698305, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.004133676422371141, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.37002560223688247, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.339621135601399, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.696536415471214, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1723034175101894, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.17567477467177928, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6674182157073871, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11077160985832257, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.209657063258726, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.0463337760332645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3848061431770076, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9605088942760113, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1296381994715585, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.22328555103041853, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6066159427061943, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2660623923243706, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.19014786337206413, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.212618545910185, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.408318725218811, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7098104790698305, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.18483597958379738, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2217376668305517, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.339621135601399, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3610247139427127, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1723034175101894, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.17567477467177928, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6674182157073871, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.777171233180593, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.209657063258726, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.495692211815427, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1237560007799892, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.047326757866612335, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6644355826960496, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.06196566440953141, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6066159427061943, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2660623923243706, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.20577975044893348, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.25886640956129, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.7719621179419693, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7098104790698305, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2324166809959796, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.62072783894404, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.339621135601399, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.696536415471214, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5042243370193615, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.05094704756808521, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6674182157073871, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0479562524155892, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.7495201452926397, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.495692211815427, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3848061431770076, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09068160686864701, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5051683621125027, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18006950843156294, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8262196117583984, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2660623923243706, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.20577975044893348, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8500100551604155, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.4865719699134523, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.16794343879237872, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.18483597958379738, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9591538526530434, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8936651721730122, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2749402081490575, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1723034175101894, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.05094704756808521, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6674182157073871, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9619113733219666, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.36436239471576, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.495692211815427, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3848061431770076, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09068160686864701, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5051683621125027, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18006950843156294, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6066159427061943, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2660623923243706, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7720654979303733, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.109444298721728, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.7719621179419693, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.16794343879237872, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6034050871169447, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2217376668305517, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8936651721730122, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2749402081490575, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.665645881792461, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.614171093072629, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6339662788126698, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1339681851587065, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.133015325734902, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.399213179512341, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3848061431770076, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9605088942760113, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.34676477955440094, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.20358398982633347, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6066159427061943, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7182641618826056, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.20577975044893348, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.212618545910185, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.7719621179419693, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.24412428268745245, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.18483597958379738, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7206661400633549, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.339621135601399, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2749402081490575, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.386214788650431, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.614171093072629, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1390989636043018, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.777171233180593, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.133015325734902, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.399213179512341, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2335155610225383, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.047326757866612335, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.34676477955440094, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.06196566440953141, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.0395205700875527, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2660623923243706, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5552817230935356, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.212618545910185, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.233630898970439, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.16794343879237872, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.004133676422371141, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2105528601398179, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.339621135601399, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.696536415471214, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.665645881792461, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.614171093072629, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6674182157073871, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.777171233180593, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.133015325734902, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.495692211815427, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4419377458482395, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9605088942760113, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.34676477955440094, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4833006244990134, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.0268009828351907, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2660623923243706, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.20577975044893348, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.212618545910185, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.7719621179419693, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.16794343879237872, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.18483597958379738, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0544821530695945, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.339621135601399, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2749402081490575, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.665645881792461, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5388916725336919, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6339662788126698, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2545356776869968, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.133015325734902, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.399213179512341, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9893772070388696, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.28776213138583784, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.34676477955440094, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.22328555103041853, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.8786265536341196, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2660623923243706, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.20577975044893348, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6043717659496948, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.269711153049727, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.16794343879237872, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.04921827413020932, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7389225215035732, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.339621135601399, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2749402081490575, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.23012287314964, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.17567477467177928, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7850389703870844, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9627993091976339, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.7509667715006967, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.399213179512341, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3848061431770076, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3051901160391233, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6644355826960496, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.06196566440953141, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.8786265536341196, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4891081766630714, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.34452382914598134, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.212618545910185, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.689875008287642, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.26070747472146, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2596235448281333, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2217376668305517, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.339621135601399, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5205453070942951, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9569296314950717, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.614171093072629, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.19854366765300901, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.777171233180593, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.18260141056626722, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.399213179512341, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3848061431770076, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9605088942760113, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.34676477955440094, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.22328555103041853, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5917268922932197, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2660623923243706, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.969195022057686, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.212618545910185, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.739211354848053, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.16124504972566645, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.18483597958379738, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6770916772716233, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.339621135601399, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2749402081490575, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1723034175101894, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.05094704756808521, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6674182157073871, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.777171233180593, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.36436239471576, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.5717319891849932, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3848061431770076, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09068160686864701, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5051683621125027, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18006950843156294, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6066159427061943, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2660623923243706, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.20577975044893348, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.212618545910185, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.333214091874445, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.16794343879237872, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.18483597958379738, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.737765732450745, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8936651721730122, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3987698839263414, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.23012287314964, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5388916725336919, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.21638252547024062, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.777171233180593, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.776716103368921, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.399213179512341, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3848061431770076, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3232587446634316, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.34676477955440094, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.06196566440953141, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6066159427061943, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2660623923243706, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.20577975044893348, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.212618545910185, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.7719621179419693, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.16124504972566645, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4911649596003167, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6770916772716233, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.339621135601399, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3507367133512247, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2741633642484562, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3458852690601999, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.48398820765821277, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.777171233180593, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.36436239471576, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.495692211815427, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1074294030819334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9605088942760113, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6027307789628031, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.22328555103041853, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1928386222094938, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0356369060498332, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.20577975044893348, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.2473754842305174, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.7719621179419693, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7098104790698305, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.18483597958379738, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2217376668305517, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8936651721730122, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1301243248531487, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.665645881792461, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.614171093072629, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6339662788126698, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.777171233180593, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.133015325734902, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.399213179512341, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.914321324260258, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9605088942760113, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.34676477955440094, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.22328555103041853, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6066159427061943, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5865786844529546, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.20577975044893348, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.212618545910185, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.7719621179419693, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.16124504972566645, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.31223791904112497, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6770916772716233, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3051271488646914, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2749402081490575, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1723034175101894, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.05094704756808521, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6674182157073871, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.49993819095520237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.467754597341992, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.495692211815427, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2949636674281111, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4742848776259059, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.31888741272703447, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.22328555103041853, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6066159427061943, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4891081766630714, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.48711000617034916, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.212618545910185, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.293156031328428, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7098104790698305, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2596235448281333, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2217376668305517, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8936651721730122, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2749402081490575, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18003462315509752, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5388738188626878, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.848510691599567, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6645619412105217, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.198066177438283, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.522836995755545, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.36586420833618694, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12301121742939053, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4437712379024703, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2405695298900588, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4166399855244414, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5077591623321431, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.252184980837013, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.793279206781165, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.557433298769772, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8999211825801553, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8654272658753552, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8629057522792112, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6255620581969585, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.49598306940161585, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9597565762694376, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4840571058893499, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.0607621170693013, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6645619412105217, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.975687840743017, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9158775055236938, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6051002569919366, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12301121742939053, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4437712379024703, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2405695298900588, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8339407836026342, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.249932758399157, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.6385894221656487, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5156784276125168, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.557433298769772, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.190414244553229, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9837988490850909, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8629057522792112, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.24061155185085747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3803636163991035, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5029527591604144, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5388738188626878, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.242629403740457, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6645619412105217, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.198066177438283, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.522836995755545, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.36586420833618694, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8343736531139228, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.024678374248757715, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4334683694693724, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9365634973227106, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.639235939215156, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.6385894221656487, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0088196579018134, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.557433298769772, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8999211825801553, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8654272658753552, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8629057522792112, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6255620581969585, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3920044019290643, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18425745183854414, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7490074031218011, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.242629403740457, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6645619412105217, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.975687840743017, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03639956240666453, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9095815867718062, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8343736531139228, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.0421028862427921, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4334683694693724, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4166399855244414, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.639235939215156, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.9656081356681825, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.04888329404213, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 5.41792485909349, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.190414244553229, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8654272658753552, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7122695507845311, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1645027990118806, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2063000283897325, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18425745183854414, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7490074031218011, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.242629403740457, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6645619412105217, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.125911594494208, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9158775055236938, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5142623227328493, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8343736531139228, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.091854114205004, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1617393997512067, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9554497506447297, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.639235939215156, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.6829689065166042, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.2944981380003884, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.346930864104957, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.190414244553229, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9837988490850909, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8629057522792112, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1645027990118806, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2063000283897325, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1947851714903933, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5388738188626878, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.0607621170693013, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3998727417537479, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.455065855820452, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9158775055236938, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.36586420833618694, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.27031650845896277, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4437712379024703, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8092183946035425, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4166399855244414, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5077591623321431, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9513588206570969, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.793279206781165, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.557433298769772, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8999211825801553, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9837988490850909, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9596539549187564, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1123626563434497, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3803636163991035, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6691632878259941, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.436742350297777, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.990947686101997, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3075684189155865, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.975687840743017, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6971509596122675, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.36586420833618694, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9760475628693916, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4437712379024703, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4014428710686864, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4166399855244414, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.054517078338371, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.945509258875563, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.735363137367282, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.3789343522067785, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8999211825801553, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5389632921830729, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8629057522792112, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7685261633872011, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.49598306940161585, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9623802150302431, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7490074031218011, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.990947686101997, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6588161880821748, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.975687840743017, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03639956240666453, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9095815867718062, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8343736531139228, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.850150759350878, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7916516740534003, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2524812942909722, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.492770551657978, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.6385894221656487, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.04888329404213, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.542595137543986, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9250819306571774, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.020892476955236, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8606606167108128, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1123626563434497, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2063000283897325, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18003462315509752, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5388738188626878, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.438771601332259, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5153305482298873, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.661114799309317, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6971509596122675, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.760090632670245, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12301121742939053, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4437712379024703, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.39549143015161314, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1869455391896835, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.492770551657978, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.252184980837013, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.2518153398013103, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 5.045255131920143, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8999211825801553, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8654272658753552, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1721253649752312, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5728079953256275, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6705749817502391, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3989988203385488, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7490074031218011, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.72218858335625, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6645619412105217, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.259830677663475, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03639956240666453, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.36586420833618694, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12301121742939053, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.024678374248757715, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4334683694693724, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2366925518553311, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.639235939215156, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.6385894221656487, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.793279206781165, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.9672655371641143, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.023428649119203726, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7119624878639863, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7122695507845311, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1645027990118806, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.707087370679623, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7610592721240969, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7490074031218011, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.242629403740457, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6645619412105217, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 6.036258682850196, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03639956240666453, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.223514162435141, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9760475628693916, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.181687889433417, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4334683694693724, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1869455391896835, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.492770551657978, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.3232377893169045, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.735363137367282, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.346930864104957, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9250819306571774, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8654272658753552, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8782130121148639, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5791583229925513, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2063000283897325, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18003462315509752, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.915010296787534, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.0280153217115657, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6645619412105217, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.975687840743017, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2837041767238019, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9003390117503701, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9760475628693916, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.041581918447441, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4334683694693724, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4166399855244414, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.492770551657978, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.945509258875563, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.735363137367282, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.399385893052225, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9250819306571774, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4555636667641706, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4032329611782028, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1645027990118806, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2063000283897325, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18003462315509752, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5866064028635692, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.72218858335625, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6645619412105217, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.876278105311727, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.522836995755545, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.36586420833618694, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12301121742939053, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4437712379024703, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.45736414370426615, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2106825191517618, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5077591623321431, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.945509258875563, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.793279206781165, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.122553262348034, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.023428649119203726, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7119624878639863, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8629057522792112, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6255620581969585, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5968290425077423, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18425745183854414, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6156419485940818, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.242629403740457, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1730598053745918, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.301095260817827, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03639956240666453, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9095815867718062, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8343736531139228, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.024678374248757715, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4334683694693724, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9702230596121365, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.639235939215156, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.6385894221656487, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.017076491677573, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.346930864104957, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.190414244553229, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2945103585736041, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.027074809384706, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1645027990118806, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2063000283897325, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18003462315509752, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2122441133570398, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.848510691599567, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6645619412105217, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4239783004734887, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.522836995755545, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.36586420833618694, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12301121742939053, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4437712379024703, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2405695298900588, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4891347423194663, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5077591623321431, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5927118268001326, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.913839637650984, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.557433298769772, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0842769246442148, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8654272658753552, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8629057522792112, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6663224818517448, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.834869740575984, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18003462315509752, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.436742350297777, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.990947686101997, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5854290524214198, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.665768778831259, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05944877844892005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9095815867718062, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9760475628693916, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.850150759350878, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.39549143015161314, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.113499905595718, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.492770551657978, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.945509258875563, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.735363137367282, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.346930864104957, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9250819306571774, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8654272658753552, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8629057522792112, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1123626563434497, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6705749817502391, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7549765805005253, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5866064028635692, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.72218858335625, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6645619412105217, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.438081646795945, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.020174466510280764, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.24840871125650155, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5309047117103789, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20737859408870354, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.45736414370426615, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2106825191517618, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.11807099056421932, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.252184980837013, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.793279206781165, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.557433298769772, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.069817162985433, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7119624878639863, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5165456996853413, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6255620581969585, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.49598306940161585, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18425745183854414, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4840571058893499, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.0607621170693013, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6645619412105217, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.975687840743017, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9158775055236938, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.24943234674141435, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8617489157619773, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4437712379024703, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2405695298900588, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4166399855244414, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5077591623321431, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.166422600610039, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1829723536897916, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.821308594605192, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7366793969859171, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.702252521977276, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8629057522792112, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6255620581969585, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0493647388157024, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18003462315509752, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7490074031218011, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.72218858335625, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7042153755060205, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.876278105311727, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.522836995755545, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.36586420833618694, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8343736531139228, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.024678374248757715, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.45736414370426615, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8089951183331834, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7028713625260536, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.4331680157222335, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.793279206781165, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.762583792450343, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.190414244553229, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7119624878639863, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7122695507845311, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4460827517781061, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5968290425077423, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18425745183854414, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.12090906954275193, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.990947686101997, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.12187687526666724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.975687840743017, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03639956240666453, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5009936565142434, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9760475628693916, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.757118742251784, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9686061937594119, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1869455391896835, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.639235939215156, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.945509258875563, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.735363137367282, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.882008952219753, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9250819306571774, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8654272658753552, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5224158155151188, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1645027990118806, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6705749817502391, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18003462315509752, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9707070427858848, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7797446972704396, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6645619412105217, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.876278105311727, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.522836995755545, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.36586420833618694, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12301121742939053, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4437712379024703, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4043870977051415, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4166399855244414, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5077591623321431, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.5039605570324355, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.793279206781165, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.557433298769772, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.19168765393621587, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7119624878639863, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8629057522792112, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6255620581969585, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4087731623675213, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18425745183854414, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7411010258366708, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.562759951364093, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3381042142879213, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.77552360415524, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8510846164716601, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1104471983867774, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2912200755504808, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.143714285923775, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4629036675445652, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2869316960214916, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44900604358495466, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2051709727757807, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.793279206781165, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.7617826821565976, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.17022870120488165, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5819066787959755, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5391888971003779, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0281687853312347, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6364145951958569, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18425745183854414, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7411010258366708, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.763925630707327, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3381042142879213, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.77552360415524, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0031991151469346, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1104471983867774, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2912200755504808, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.143714285923775, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.8200941321579385, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2869316960214916, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2328709379091902, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2051709727757807, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.793279206781165, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.7617826821565976, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.06148975253477654, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9708215033176462, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.17615655715531292, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0281687853312347, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7133559134140666, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8090823197351238, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7349854623591234, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.579724752272424, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3381042142879213, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.66247308997987, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0031991151469346, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5536529195487729, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2912200755504808, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.143714285923775, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7863781621161021, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2869316960214916, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14331081747568164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2051709727757807, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8771364680943292, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.7617826821565976, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.17022870120488165, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5819066787959755, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.17615655715531292, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0281687853312347, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6364145951958569, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35076920201094375, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7411010258366708, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.763925630707327, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6442368852175168, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 6.221509566574894, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2468391765174396, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8167682319492624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2912200755504808, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.143714285923775, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4629036675445652, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2869316960214916, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.38567387469499836, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.004730012795731708, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.2207527499199804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.7617826821565976, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.17022870120488165, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5819066787959755, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.17615655715531292, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9905437871746123, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6364145951958569, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18425745183854414, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7411010258366708, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.1868706332201167, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3381042142879213, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.633719464071849, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9443960275659926, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1104471983867774, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9829033257590125, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.10268915229839493, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1331139240563215, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2869316960214916, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14331081747568164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2051709727757807, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.710978388300915, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.7617826821565976, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.17022870120488165, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.0021269197028273013, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5886838890533586, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0281687853312347, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6364145951958569, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.47829373904838857, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7411010258366708, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.763925630707327, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3381042142879213, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.359077187021524, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0031991151469346, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1104471983867774, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2912200755504808, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.143714285923775, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4629036675445652, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2869316960214916, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14331081747568164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2051709727757807, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.200912395686284, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.7617826821565976, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.17022870120488165, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5819066787959755, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.17615655715531292, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0281687853312347, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7666653690294352, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18425745183854414, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7411010258366708, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.763925630707327, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9440659795098358, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.77552360415524, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5539305336258087, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1104471983867774, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2912200755504808, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2463268263181186, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.0276283927006826, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2869316960214916, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14331081747568164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2051709727757807, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.793279206781165, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.7617826821565976, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.17022870120488165, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5819066787959755, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.17615655715531292, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2794085356621245, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6364145951958569, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18425745183854414, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.608571957779945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.474616215497904, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.31178167669756435, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 6.2706993805473115, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0031991151469346, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1226279402716164, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8222652297109554, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.143714285923775, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4629036675445652, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2869316960214916, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14331081747568164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2051709727757807, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.793279206781165, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.522804748860312, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.17022870120488165, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5819066787959755, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.17615655715531292, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9270698445573727, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4339918691508229, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07976173746955345, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7411010258366708, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.763925630707327, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3381042142879213, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 6.025128316768155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0031991151469346, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1104471983867774, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2912200755504808, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1381601116921417, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4629036675445652, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2869316960214916, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.49274379535302737, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2051709727757807, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.793279206781165, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.7617826821565976, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.17022870120488165, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5819066787959755, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11128784795668563, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0281687853312347, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4269928952228375, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18425745183854414, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7411010258366708, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.498311937135756, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3381042142879213, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.77552360415524, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0031991151469346, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1104471983867774, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2912200755504808, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12891812458878393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4629036675445652, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2869316960214916, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0752698210942635, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3715570575222427, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.793279206781165, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.7617826821565976, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.17022870120488165, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.06510658140472647, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.17615655715531292, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0281687853312347, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7619237566129278, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18425745183854414, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7411010258366708, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.763925630707327, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3381042142879213, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.813506614881811, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0031991151469346, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1104471983867774, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3458342900147332, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2935206004594322, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4629036675445652, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2869316960214916, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14331081747568164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9225126904568735, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.4413716064257986, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.7617826821565976, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2912787268716014, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5819066787959755, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2582941160224726, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8126075817128188, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7849044990283427, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18425745183854414, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7411010258366708, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.763925630707327, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5610103788013487, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.77552360415524, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0031991151469346, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1104471983867774, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2912200755504808, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.143714285923775, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4629036675445652, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4847076465933634, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.48941995053214715, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.22476297113034271, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.793279206781165, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.7617826821565976, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.16869208957585075, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5819066787959755, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.15972600854908853, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.201104957948063, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6364145951958569, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18425745183854414, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09681586533973396, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.763925630707327, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3381042142879213, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.77552360415524, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0031991151469346, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1104471983867774, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2912200755504808, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2618322815396591, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4629036675445652, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2869316960214916, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.17065510514918023, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2051709727757807, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.793279206781165, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.7617826821565976, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.17022870120488165, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.355407190461876, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.17615655715531292, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0281687853312347, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6364145951958569, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18425745183854414, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4097140051495422, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.763925630707327, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2517031567508489, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.456180970645727, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0031991151469346, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.406759897562401, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2912200755504808, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.143714285923775, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.982027597437869, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8151428807473575, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14331081747568164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.198930265436269, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.793279206781165, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.7617826821565976, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.17022870120488165, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5819066787959755, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.17615655715531292, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0281687853312347, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6364145951958569, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18425745183854414, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7411010258366708, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7043563897806395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3381042142879213, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.205042344111041, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0031991151469346, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1104471983867774, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.09561983817022085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.143714285923775, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4629036675445652, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5029644165920371, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14331081747568164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2051709727757807, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.793279206781165, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.7617826821565976, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.17022870120488165, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5819066787959755, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.17615655715531292, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0281687853312347, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5801122366235338, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18425745183854414, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7411010258366708, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.763925630707327, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3381042142879213, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.77552360415524, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0031991151469346, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1104471983867774, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2912200755504808, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.143714285923775, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4629036675445652, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2869316960214916, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14331081747568164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8143800330720292, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.19939427330588, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.022102755641156, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.023635481764155475, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5819066787959755, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.17615655715531292, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0281687853312347, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6364145951958569, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18425745183854414, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7411010258366708, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.912169386627403, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06640443605640933, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.95576496033051, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0031991151469346, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.538113734351526, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2912200755504808, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.143714285923775, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4629036675445652, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2869316960214916, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14331081747568164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2051709727757807, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.793279206781165, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.7617826821565976, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.17022870120488165, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5819066787959755, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.17615655715531292, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0281687853312347, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1194949100037452, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18425745183854414, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7411010258366708, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.763925630707327, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3381042142879213, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.77552360415524, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0031991151469346, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1104471983867774, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2912200755504808, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.143714285923775, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4629036675445652, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2869316960214916, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14331081747568164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2051709727757807, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.793279206781165, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.7617826821565976, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.17022870120488165, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5819066787959755, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.17615655715531292, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0281687853312347, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1407544694809557, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18425745183854414, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7411010258366708, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.763925630707327, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3381042142879213, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.77552360415524, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2241091884924271, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1104471983867774, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04298458494629276, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.25678661132289365, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4629036675445652, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2869316960214916, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0560797230851378, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2051709727757807, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.793279206781165, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.7617826821565976, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.17022870120488165, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5819066787959755, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.17615655715531292, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0281687853312347, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2560215627962896, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6455066625006158, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7411010258366708, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.763925630707327, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3614595585593419, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.77552360415524, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2200285146565477, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7747859602437117, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2411881766564048, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12983990519239408, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4629036675445652, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2869316960214916, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14331081747568164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2051709727757807, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.793279206781165, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.7617826821565976, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.17022870120488165, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9491261663354409, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.17615655715531292, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0281687853312347, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6364145951958569, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18425745183854414, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7411010258366708, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.763925630707327, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8634795133682451, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.77552360415524, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0031991151469346, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1104471983867774, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.46626809875120934, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.143714285923775, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.322173595410463, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2869316960214916, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14331081747568164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2051709727757807, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.793279206781165, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.7617826821565976, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14777676785563404, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5819066787959755, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3154058883423768, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0281687853312347, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6364145951958569, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18425745183854414, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7411010258366708, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.763925630707327, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3154109263465084, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.77552360415524, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0031991151469346, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1104471983867774, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2912200755504808, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.143714285923775, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.275037178624193, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2869316960214916, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.21657417360073627, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2525647087933525, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.793279206781165, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.7617826821565976, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.17022870120488165, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5819066787959755, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6705872695510979, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.397821400345543, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6364145951958569, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.05203169733742716, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7411010258366708, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.763925630707327, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.43640347564737625, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.994569885272159, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0031991151469346, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.014468107165117, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2912200755504808, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.143714285923775, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.6472219533594443, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2869316960214916, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.37341338045100136, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2051709727757807, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.554926668535847, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.568102230334193, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5150761745316675, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8684445111351794, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.17615655715531292, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0281687853312347, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6364145951958569, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18425745183854414, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7411010258366708, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.763925630707327, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3381042142879213, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.77552360415524, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0031991151469346, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.19223071601811148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2912200755504808, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.143714285923775, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4332074744701133, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2869316960214916, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14331081747568164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2051709727757807, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.3089519891341506, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.7617826821565976, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.026944711170115, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5819066787959755, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9650843927143025, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0281687853312347, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6364145951958569, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18425745183854414, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5682999157877497, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.763925630707327, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3381042142879213, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.77552360415524, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.45660437324737835, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1104471983867774, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2912200755504808, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.143714285923775, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4629036675445652, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2869316960214916, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3879645241821189, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.4157372991659605, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.793279206781165, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.026438259922431, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.17022870120488165, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5819066787959755, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8905217895228601, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0281687853312347, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5689665903441705, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18425745183854414, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7411010258366708, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.763925630707327, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3381042142879213, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.77552360415524, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0031991151469346, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0515724126294135, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2912200755504808, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.143714285923775, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4629036675445652, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2869316960214916, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2682084094439956, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.456498994884514, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.793279206781165, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4170019017273343, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1090219418615046, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5819066787959755, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0087220574783828, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9948818742072597, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6364145951958569, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7108059702822209, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.722829130267937, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.763925630707327, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3381042142879213, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.77552360415524, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6487299334232541, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1104471983867774, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2912200755504808, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.143714285923775, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4629036675445652, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2869316960214916, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14331081747568164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2051709727757807, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.793279206781165, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.7617826821565976, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.17022870120488165, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5819066787959755, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.17615655715531292, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2417373982990005, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6364145951958569, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.02757481839479481, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.21895333058411354, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.720136369921076, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.84767393399633, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.003081349441952, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.30573698268296123, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3533638706408313, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7803389141404358, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6925446857344661, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1726056768540432, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.2780098073485817, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.8195537261794983, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.0386187881377706, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2421263887099041, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.574298699511016, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7820546578568965, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.170183814520859, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.34298171006021255, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4331911164979634, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7158925339671396, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18425745183854414, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.722814649719834, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.720136369921076, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.84767393399633, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.003081349441952, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4977159542661845, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3533638706408313, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7803389141404358, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6925446857344661, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5151893087863257, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.2780098073485817, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.8195537261794983, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.15582862523659, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2421263887099041, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.7617826821565976, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7820546578568965, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.170183814520859, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.34298171006021255, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4331911164979634, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7158925339671396, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18425745183854414, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.21895333058411354, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.577995085834569, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.84767393399633, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.003081349441952, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.41453960500209647, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3533638706408313, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.51057453973685, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6925446857344661, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5151893087863257, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.2780098073485817, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.4541030688631675, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.15582862523659, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2421263887099041, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.7617826821565976, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7820546578568965, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.170183814520859, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.34298171006021255, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6588959655108375, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7158925339671396, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.576373116724624, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9899987499624647, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.9245166515308068, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.84767393399633, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.118571694640146, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8024848756013748, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3533638706408313, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.08455483966963317, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6925446857344661, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5151893087863257, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.2780098073485817, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.8195537261794983, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.15582862523659, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.39710358505725496, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.7617826821565976, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7820546578568965, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.05301058080157395, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.34298171006021255, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4331911164979634, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7158925339671396, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6869367748867993, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6068227720056671, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.408445102123266, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.84767393399633, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.32366058226032024, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7081763136061513, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.4176143138130852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5552453075531196, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4407668914860714, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.264812425479737, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.2780098073485817, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7130613528475445, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.15582862523659, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7769962830206916, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.372448924327452, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6964288280558077, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3098741018614096, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.0915928468550744, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.026078647946507, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1248320414410378, enabled: true}
species:
  - id: 25
    best_fitness: 10
    last_improved: 27
    created: 22
    members: [9900, 9901, 9902, 9903, 9904, 9905, 9906, 9907, 9908, 9909, 9910, 9911, 9912, 9913, 9914, 9915, 9916]
    representative:
      id: 9811
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.39555420215502457, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.6258531742304398, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -4.494433895277908, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.7760789415773968, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 3.302328440181674, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.1966599438075383, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.5410059048450016, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.9196144107999246, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.6310566345286341, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -3.6938049951223366, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.3059904281986077, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.3231654695401127, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.741261838094881, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.369671311648747, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 3.5460201328756065, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.2348258371588927, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.10938644142882, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.31406614729850046, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.5556242910621747, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.04157875168883762, enabled: true}
  - id: 152
    best_fitness: 10
    last_improved: 84
    created: 82
    members: [9917, 9918, 9919, 9920, 9922, 9923, 9924, 9925, 9927, 9928, 9952, 9964, 9968, 9969, 9970, 9972, 9973, 9975, 9976, 9977, 9978, 9980, 9981, 9982, 9983, 9984, 9985, 9986, 9988, 9989, 9990, 9991, 9992, 9994, 9995, 9997, 9998]
    representative:
      id: 9841
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.1398376679558082, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.8779773778355602, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -3.0202633640217593, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.3381042142879213, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 4.2384427177345145, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.837022055913125, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 2.3533638706408313, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.3390942846804053, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.24273179380728768, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.7691005304182446, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.8376006697077236, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.23229352101344125, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 2.3479275422204364, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.1989509768265476, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 4.372448924327452, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.032753428714075605, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.13331450274602452, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.7075347034065218, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.0281687853312347, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.7158925339671396, enabled: true}
  - id: 174
    best_fitness: 10
    last_improved: 92
    created: 91
    members: [9930, 9931, 9932, 9933, 9934, 9935, 9936, 9937, 9938, 9939, 9940, 9941, 9942, 9943, 9944, 9945, 9946]
    representative:
      id: 9855
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.6002671558455883, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.1258170555086744, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.055298862004012544, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.1649538153079484, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 4.36436239471576, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.9078304595912723, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.7758140211635998, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.5438672017537687, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.5663819751639216, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.06196566440953141, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.6346758218880746, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.2660623923243706, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.9624470335614674, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.212618545910185, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 3.7719621179419693, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.5408723858973855, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.18483597958379738, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.2217376668305517, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.339621135601399, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.3200342455724507, enabled: true}
  - id: 181
    best_fitness: 10
    last_improved: 96
    created: 94
    members: [9947, 9948, 9949, 9950, 9951, 9953, 9954, 9955, 9956, 9957, 9958, 9959, 9960, 9961, 9962, 9963, 9965, 9966, 9967]
    representative:
      id: 9886
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.18425745183854414, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.4840571058893499, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -3.0607621170693013, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.6645619412105217, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 4.975687840743017, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.9158775055236938, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.5142623227328493, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.12301121742939053, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.4437712379024703, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.2405695298900588, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 2.043328074489131, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.249932758399157, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 2.6385894221656487, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.2944981380003884, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 4.557433298769772, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.190414244553229, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.9837988490850909, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.8629057522792112, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.1123626563434497, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.3803636163991035, enabled: true}
  - id: 187
    best_fitness: 10
    last_improved: 96
    created: 96
    members: [9971, 9974, 9979, 9987, 9993]
    representative:
      id: 9838
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.18425745183854414, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.7411010258366708, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.763925630707327, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.3381042142879213, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 5.77552360415524, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.0031991151469346, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.1104471983867774, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.2912200755504808, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.143714285923775, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.4629036675445652, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.2869316960214916, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.14331081747568164, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 2.2051709727757807, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.793279206781165, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 3.7617826821565976, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.17022870120488165, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.5819066787959755, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.17615655715531292, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.0281687853312347, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.6364145951958569, enabled: true}
  - id: 192
    best_fitness: 1.4055684398554256
    last_improved: 98
    created: 98
    members: [9929]
    representative:
      id: 9835
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.7474528622404057, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.6699338171760567, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -3.0202633640217593, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.5321472399126683, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 4.975687840743017, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.3206368481773064, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.4375474960743768, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.2912200755504808, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.7643454115844631, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.6077426018947976, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.8376006697077236, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.5725632246174093, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 2.15582862523659, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.132150331625778, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.5657469901844256, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.17022870120488165, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.48447839108178303, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.7075347034065218, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.9260025811451003, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.7158925339671396, enabled: true}
  - id: 193
    best_fitness: 1.0743712024906713
    last_improved: 98
    created: 98
    members: [9996]
    representative:
      id: 9849
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.17134178285067916, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.21895333058411354, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -3.803663209118877, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.84767393399633, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 5.003081349441952, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.7081763136061513, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 2.4176143138130852, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.448262496321262, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.7664889601163818, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.377799293772615, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 2.2780098073485817, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -2.9553754722373644, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 2.15582862523659, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.132150331625778, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 4.372448924327452, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.9414117005544975, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.3098741018614096, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.0915928468550744, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.46160057068444793, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.12109985770341675, enabled: true}
  - id: 195
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9921, 9926]
    representative:
      id: 9921
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.42257974219020866, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.32917168063320323, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.989076526003596, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.6902502731743811, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 5.470162586038796, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.30624921091693125, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 2.392241671016099, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.6487341612516442, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.16220249337671339, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.16351815607192544, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.5310842575943486, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.14331081747568164, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 2.702816211235358, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.7752787027392025, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 4.612352378257699, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.6138183465781524, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.5999462107447346, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.0594261421164868, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.3484689138340986, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.08526673015635039, enabled: true}
  - id: 196
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9999]
    representative:
      id: 9999
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.6869367748867993, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.6068227720056671, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -4.408445102123266, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.84767393399633, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.32366058226032024, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.7081763136061513, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 2.4176143138130852, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.5552453075531196, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.4407668914860714, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.264812425479737, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 2.2780098073485817, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.7130613528475445, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 2.15582862523659, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.7769962830206916, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 4.372448924327452, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.6964288280558077, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.3098741018614096, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.0915928468550744, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.026078647946507, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.1248320414410378, enabled: true}
champion:
  fitness: 10
  generation: 22
  genome:
    id: 2266
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.867452971736101, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4778550641344999, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.11048448684983081, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9281946438881252, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0045417101837981, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3009416893825097, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9910873064432623, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9244525133093381, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9458200745221106, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9742102524838085, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6596329956501241, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1315402165130124, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.16246785094525262, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2254258886520544, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9374041071742837, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7449186352217344, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4210734234593956, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9942540891925478, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.180345197838875, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4583132595230033, enabled: true}
history:
  - [0, 3.0415918442928525, 0.037224093958179647, 0.30944042492250223, 0, 17, 4, 6, 20, 0]
  - [1, 3.0415918442928525, 0.030451481358778395, 0.3026311470307236, 0, 100, 5, 6, 20, 0]
  - [2, 6.00617751477228, 0.09595295433727037, 0.6679248321244713, 0, 227, 5, 6, 20, 0]
  - [3, 6.00617751477228, 0.1569565011438834, 0.8683724503715538, 0, 300, 2, 6, 20, 0]
  - [4, 6.00617751477228, 0.14215154338063754, 0.6935236828463994, 0, 400, 2, 6, 20, 0]
  - [5, 6.00617751477228, 0.186528815549393, 0.7547601702042828, 0, 500, 3, 6, 20, 0]
  - [6, 6.00617751477228, 0.15164331660468044, 0.7331095138789963, 0, 600, 3, 6, 20, 0]
  - [7, 6.00617751477228, 0.13680584214110778, 0.6997310736751101, 0, 700, 3, 6, 20.01, 0.01]
  - [8, 6.00617751477228, 0.16376155485427937, 0.7011645850642877, 0, 800, 3, 6, 20, 0]
  - [9, 6.00617751477228, 0.1785162140568496, 0.7844555971278754, 0, 900, 6, 6, 20, 0]
  - [10, 6.00617751477228, 0.2533997203664565, 0.9924475802923889, 0, 1000, 4, 6, 20, 0]
  - [11, 7.213397867022077, 0.3333351796816722, 1.3559627000091885, 0, 1147, 2, 6, 20, 0]
  - [12, 8.695965742546468, 0.3852202104829843, 1.5820390283122703, 0, 1210, 2, 6, 20, 0]
  - [13, 8.695965742546468, 0.22513896045341802, 1.1667233822984715, 0, 1300, 1, 6, 20, 0]
  - [14, 8.695965742546468, 0.2238726349791427, 1.1925686437189669, 0, 1400, 1, 6, 20, 0]
  - [15, 8.695965742546468, 0.0902615866305538, 0.865187994567564, 0, 1500, 4, 6, 20, 0]
  - [16, 8.750622197702729, 0.29826534783242026, 1.4320295134575651, 0, 1631, 2, 6, 20, 0]
  - [17, 8.750622197702729, 0.2521337288689002, 1.346025044972593, 0, 1700, 5, 6, 20.01, 0.01]
  - [18, 8.750622197702729, 0.3421013104912973, 1.4724200170549826, 0, 1800, 4, 6, 19.96, 0.02]
  - [19, 8.750622197702729, 0.38916280099939565, 1.1787982469513354, 0, 1900, 6, 6, 20, 0]
  - [20, 8.750622197702729, 0.5611060080010399, 1.5312715429625483, 0, 2019, 8, 6, 20, 0]
  - [21, 8.750622197702729, 1.1619311385915387, 2.3602529607102207, 0, 2100, 2, 6, 20, 0]
  - [22, 10, 1.0572110569075892, 2.1137499171818854, 0, 2266, 5, 6, 20, 0]
  - [23, 10, 1.6065305190223853, 2.8307855802664155, 0, 2300, 7, 6, 20.01, 0.01]
  - [24, 10, 1.3402062709048972, 2.2968651992849054, 0, 2400, 7, 6, 20, 0]
  - [25, 10, 1.1134598226360601, 2.3071283286822193, 0, 2500, 10, 6, 20, 0]
  - [26, 10, 1.224376024199949, 2.261521623185879, 0, 2600, 9, 6, 20, 0]
  - [27, 10, 1.5114370235643417, 2.5234475676416204, 0, 2700, 6, 6, 20, 0]
  - [28, 10, 1.734754972802272, 2.9758901494553958, 0, 2800, 7, 6, 20, 0]
  - [29, 10, 2.252426830969386, 3.283029172273964, 0, 2900, 6, 6, 20, 0]
  - [30, 10, 2.36057640988889, 3.5143950916232325, 0, 3000, 5, 6, 20, 0]
  - [31, 10, 1.9285416394648707, 3.1220432547529215, 0, 3108, 7, 6, 20, 0]
  - [32, 10, 1.9999648070641396, 3.1519199904062503, 0, 3200, 5, 6, 20.01, 0.01]
  - [33, 10, 1.6833169415701148, 3.117762153926332, 0, 3302, 6, 6, 20, 0]
  - [34, 10, 2.847447791786329, 3.4095050918300647, 0, 3400, 8, 6, 20, 0]
  - [35, 10, 2.1365367782961804, 3.3719040350499725, 0, 3512, 7, 6, 20, 0]
  - [36, 10, 2.4332456056499923, 3.316059786799858, 0, 3600, 7, 6, 20, 0]
  - [37, 10, 1.8875154366678013, 3.16077655087455, 0, 3727, 6, 6, 20.02, 0.02]
  - [38, 10, 2.5484732008175333, 3.48880708451995, 0, 3818, 7, 6, 20.01, 0.01]
  - [39, 10, 2.0939272762325096, 3.3918162156343534, 0, 3910, 6, 6, 20, 0]
  - [40, 10, 2.7782428706732984, 3.634992461356143, 0, 4014, 8, 6, 20, 0]
  - [41, 10, 2.6257434271974267, 3.6267656795055077, 0, 4104, 10, 6, 20, 0]
  - [42, 10, 2.2007549385733993, 3.2846676231728518, 0, 4200, 8, 6, 20, 0]
  - [43, 10, 3.6511701218885553, 3.9433599495354756, 0, 4300, 7, 6, 20, 0]
  - [44, 10, 2.4281441078407533, 3.494811014902357, 0, 4445, 10, 6, 20, 0]
  - [45, 10, 3.5343806078695126, 4.135955614956713, 0, 4500, 8, 6, 20, 0]
  - [46, 10, 3.01076831307447, 3.9882736287433107, 0, 4600, 7, 6, 20, 0]
  - [47, 10, 3.0695314921167665, 4.22228717601953, 0, 4700, 10, 6, 20, 0]
  - [48, 10, 3.604529968947995, 4.493290266657504, 0, 4800, 5, 6, 20, 0]
  - [49, 10, 2.718618512678796, 4.030488573132422, 0, 4900, 12, 6, 20, 0]
  - [50, 10, 3.0097880830130377, 4.195002415387683, 0, 5002, 13, 6, 20.01, 0.01]
  - [51, 10, 3.702170361124429, 4.3581666021842205, 0, 5100, 9, 6, 20, 0]
  - [52, 10, 3.228277680689636, 4.4084504582257065, 0, 5200, 8, 6, 20, 0]
  - [53, 10, 3.396909126145425, 4.43924498207919, 0, 5300, 10, 6, 20, 0]
  - [54, 10, 2.748261164915362, 4.141437818880976, 0, 5400, 10, 6, 20, 0]
  - [55, 10, 3.9070912930332, 4.603371479785225, 0, 5500, 9, 6, 20, 0]
  - [56, 10, 3.6254812464717987, 4.458080993398975, 0, 5600, 7, 6, 20, 0]
  - [57, 10, 3.320742397443742, 4.292937505695324, 0, 5700, 8, 6, 20, 0]
  - [58, 10, 2.9682992165173716, 4.165584957810235, 0, 5800, 7, 6, 20, 0]
  - [59, 10, 3.724522529830665, 4.391668252656143, 0, 5900, 7, 6, 20, 0]
  - [60, 10, 3.733817171840102, 4.463939286109548, 0, 6000, 7, 6, 20, 0]
  - [61, 10, 4.1298192959499485, 4.469922227084048, 0, 6100, 8, 6, 20, 0]
  - [62, 10, 4.3657254978593985, 4.600247950214469, 0, 6200, 8, 6, 20, 0]
  - [63, 10, 4.181087737253109, 4.528019341438799, 0, 6300, 8, 6, 20, 0]
  - [64, 10, 3.1456795446661987, 4.31126599187523, 0, 6400, 5, 6, 20, 0]
  - [65, 10, 4.058157129475294, 4.525986915335118, 0, 6500, 7, 6, 20, 0]
  - [66, 10, 3.6275042793842744, 4.394863857415394, 0, 6600, 7, 6, 20, 0]
  - [67, 10, 3.3528744891336038, 4.3575588333212405, 0, 6700, 5, 6, 20, 0]
  - [68, 10, 4.099297441208185, 4.422896346848677, 0, 6800, 4, 6, 20, 0]
  - [69, 10, 2.875316890010638, 4.127777363597727, 0, 6900, 7, 6, 20, 0]
  - [70, 10, 1.8562474782969565, 3.527504537848692, 0, 7000, 6, 6, 20, 0]
  - [71, 10, 3.002993608619809, 4.019669315900184, 0, 7100, 7, 6, 20, 0]
  - [72, 10, 3.9000582617310817, 4.189804548130452, 0, 7200, 8, 6, 20.01, 0.01]
  - [73, 10, 2.6643564871904966, 3.7110026640916196, 0, 7300, 10, 6, 20, 0]
  - [74, 10, 2.9335908212709985, 3.698698198952851, 0, 7400, 9, 6, 20, 0]
  - [75, 10, 2.2459461716995226, 3.3537844407781154, 0, 7500, 5, 6, 20.01, 0.01]
  - [76, 10, 2.4438001539175236, 3.6740036695545024, 0, 7600, 6, 6, 20, 0]
  - [77, 10, 2.810890355415992, 3.7966398480783994, 0, 7700, 6, 6, 20, 0]
  - [78, 10, 3.097075961683064, 4.015673247880413, 0, 7800, 9, 6, 20, 0]
  - [79, 10, 2.3700995759679953, 3.6905469303891643, 0, 7900, 13, 6, 20, 0]
  - [80, 10, 2.932507298827375, 3.884310732471982, 0, 8000, 9, 6, 20, 0]
  - [81, 10, 3.628323207520343, 4.166990755266636, 0, 8100, 9, 6, 20, 0]
  - [82, 10, 3.2057125658938475, 4.083255349075547, 0, 8200, 8, 6, 20, 0]
  - [83, 10, 3.26437379905407, 4.100675861559047, 0, 8300, 11, 6, 20, 0]
  - [84, 10, 3.131047049151249, 4.051471755731508, 0, 8400, 8, 6, 20, 0]
  - [85, 10, 3.7111421066485484, 4.197940307992126, 0, 8500, 8, 6, 20, 0]
  - [86, 10, 3.2297357770236768, 3.87800643528112, 0, 8600, 13, 6, 20.01, 0.01]
  - [87, 10, 2.537204442523751, 3.652821194486111, 0, 8700, 9, 6, 20.01, 0.01]
  - [88, 10, 3.093128698660874, 3.821074592418496, 0, 8800, 12, 6, 20, 0]
  - [89, 10, 3.657655986578051, 4.191639018299654, 0, 8900, 7, 6, 20, 0]
  - [90, 10, 3.724974531569549, 4.227493962454734, 0, 9000, 6, 6, 20, 0]
  - [91, 10, 4.19744972830353, 4.425273152022594, 0, 9100, 7, 6, 20, 0]
  - [92, 10, 4.146637918022901, 4.362364927367992, 0, 9200, 6, 6, 20, 0]
  - [93, 10, 3.98709336200049, 4.265425114889581, 0, 9300, 6, 6, 20, 0]
  - [94, 10, 3.6430310422471974, 4.381513365530785, 0, 9400, 6, 6, 20, 0]
  - [95, 10, 4.12461238733136, 4.429374842036438, 0, 9500, 10, 6, 20, 0]
  - [96, 10, 3.982751965762676, 4.541681386679758, 0, 9600, 10, 6, 20, 0]
  - [97, 10, 4.342551120409233, 4.390768640218672, 0, 9700, 9, 6, 20, 0]
  - [98, 10, 3.6297694113354324, 4.319062017907052, 0, 9800, 8, 6, 20, 0]
# checksum fnv1a64 360306b2bd0ad5ad
